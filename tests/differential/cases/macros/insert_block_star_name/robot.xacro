<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="**content *one">
    <w>
      <xacro:insert_block name="one"/>
      <xacro:insert_block name="content"/>
    </w>
  </xacro:macro>
  <xacro:m>
    <c><i1/><i2/></c>
    <o/>
  </xacro:m>
</robot>
