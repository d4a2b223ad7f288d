<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="ünïcødé"/>
  <a v="${p} → ✓">日本語 ${p}</a>
</robot>
