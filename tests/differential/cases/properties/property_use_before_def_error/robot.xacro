<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a v="${later}"/>
  <xacro:property name="later" value="1"/>
</robot>
