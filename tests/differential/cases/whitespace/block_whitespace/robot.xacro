<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="b">

     <c/>

     <d/>
  </xacro:property>
  <a>
     <xacro:insert_block name="b"/>
  </a>
</robot>
