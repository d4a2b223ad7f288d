<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a:=1 b:=1.5 c:=true">
    <x a="${a + 1}" b="${b * 2}" c="${c}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
