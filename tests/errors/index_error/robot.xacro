<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="offsets" value="${[0.1, 0.2, 0.3]}"/>
  <joint name="j" type="fixed"><origin xyz="${offsets[3]} 0 0"/></joint>
</robot>
