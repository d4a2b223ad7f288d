<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:property name="p" value="3"/>
<xacro:macro name="m" params="v"><x v="${v}"/></xacro:macro>
</robot>
