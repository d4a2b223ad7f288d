<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="v" value="${python.vars}"/>
  <xacro:property name="t" value="${v(python.type)}"/>
  <link name="${t['__subclasses__']}"/>
</robot>
