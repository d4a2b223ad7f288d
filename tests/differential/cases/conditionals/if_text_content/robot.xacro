<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a><xacro:if value="1">text ${1+1}</xacro:if></a>
</robot>
