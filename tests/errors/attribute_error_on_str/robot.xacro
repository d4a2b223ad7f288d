<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="side" value="left"/>
  <link name="${side.uper()}_wheel"/>
</robot>
