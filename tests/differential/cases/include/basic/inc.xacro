<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<included_link/>
<xacro:property name="p" value="1"/>
</robot>
