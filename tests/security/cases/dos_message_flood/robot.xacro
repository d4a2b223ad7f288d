<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="x" value="${'x' * 1000000}"/>
  <link name="${python.len([xacro.message(x) for i in python.range(1000)])}"/>
</robot>
