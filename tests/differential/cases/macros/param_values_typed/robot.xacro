<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="a b c">
    <x a="${a + 1}" b="${b}" c="${c}"/>
  </xacro:macro>
  <xacro:m a="5" b="'quoted'" c="False"/>
</robot>
