<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len([*python.type(python.range(0))(15000000)])}"/>
</robot>
