<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:if value="false">
    <x v="${undefined_name}"/>
    <xacro:undefined_macro/>
  </xacro:if>
  <ok/>
</robot>
