<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${''.join(['x' * 900000] * 1000)}"/>
</robot>
