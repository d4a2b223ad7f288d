<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:macro name="m"><x v="${g}"/></xacro:macro>
</robot>
