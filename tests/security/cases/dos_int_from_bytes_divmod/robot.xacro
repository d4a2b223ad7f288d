<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.divmod(python.int.from_bytes(b'\xff' * 1000000, 'big'), python.int.from_bytes(b'\xfe' * 500000, 'big'))[1] > 0}"/>
</robot>
