<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="$(eval 2 * 3)"/>
  <x v="${p + 1}"/>
</robot>
