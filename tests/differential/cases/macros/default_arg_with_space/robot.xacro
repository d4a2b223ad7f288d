<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a:=$(optenv XACRO_TEST_UNSET_VAR d e) b:=2">
    <x a="${a}" b="${b}"/>
  </xacro:macro>
  <xacro:m/>
</robot>
