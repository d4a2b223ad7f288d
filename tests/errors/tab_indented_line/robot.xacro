<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
	<xacro:property name="radius" value="0.1"/>
	<link name="w">
		<visual><geometry><cylinder radius="${radious}" length="0.1"/></geometry></visual>
	</link>
</robot>
