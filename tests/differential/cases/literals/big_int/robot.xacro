<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="123456789012345678901234567890"/>
  <a v="${p * 10}">${p * 10}</a>
</robot>
