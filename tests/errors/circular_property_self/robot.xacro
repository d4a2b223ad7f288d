<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="offset" value="${offset + 0.1}"/>
  <joint name="j" type="fixed"><origin xyz="${offset} 0 0"/></joint>
</robot>
