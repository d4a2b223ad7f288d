<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="label" value="left"/>
  <joint name="j" type="fixed"><origin xyz="${label + 1} 0 0"/></joint>
</robot>
