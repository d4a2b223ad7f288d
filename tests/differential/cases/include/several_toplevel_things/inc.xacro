<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
text in include
<!-- c -->
<e1/>
<xacro:property name="p" value="1"/>
<xacro:macro name="m"><e2 p="${p}"/></xacro:macro>
<e3/>
</robot>
