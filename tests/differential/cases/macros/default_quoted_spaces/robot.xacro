<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a:='x y z' b">
    <x a="${a}" b="${b}"/>
  </xacro:macro>
  <xacro:m b="1"/>
</robot>
