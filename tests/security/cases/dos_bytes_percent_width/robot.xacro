<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(b'%*d' % (600000000, 1))}"/>
</robot>
