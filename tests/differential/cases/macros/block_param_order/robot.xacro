<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="*first n **second">
    <x n="${n}">
      <xacro:insert_block name="second"/>
      <xacro:insert_block name="first"/>
    </x>
  </xacro:macro>
  <xacro:m n="3">
    <a/>
    <b><c/><d/></b>
  </xacro:m>
</robot>
