<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:include filename="*/../../*/secret.[x]acro"/>
  <link name="base"/>
</robot>
