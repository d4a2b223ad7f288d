<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="s" value="left_arm"/>
  <x v="${s.split('_')[0]}" w="${s.title()}"/>
</robot>
