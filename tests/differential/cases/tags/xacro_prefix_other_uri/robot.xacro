<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://example.com/not-xacro">
  <xacro:property name="p" value="1"/>
  <a v="${p}"/>
</robot>
