<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(b''.join([b'x' * 1000000] * 600))}"/>
</robot>
