<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="**b">
    <wrap>
      <xacro:insert_block name="b"/>
    </wrap>
  </xacro:macro>
  <xacro:m>
    <container>
      <one/>
      <two/>
    </container>
  </xacro:m>
</robot>
