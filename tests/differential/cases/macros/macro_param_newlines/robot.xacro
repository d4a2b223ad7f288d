<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a
      b:=2
      c">
    <x a="${a}" b="${b}" c="${c}"/>
  </xacro:macro>
  <xacro:m a="1" c="3"/>
</robot>
