<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:element xacro:name="${['x' * 1000000] * 300}"/>
</robot>
