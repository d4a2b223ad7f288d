<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="a" value="size"/>
  <box>
    <xacro:attribute name="${a}" value="1 2 3"/>
  </box>
</robot>
