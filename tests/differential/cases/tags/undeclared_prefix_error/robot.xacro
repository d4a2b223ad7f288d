<?xml version="1.0"?>
<robot name="r">
  <xacro:property name="p" value="1"/>
</robot>
