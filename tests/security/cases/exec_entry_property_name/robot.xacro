<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="${python.list(python.map(python.vars, [python.type]))[0]['__subclasses__']}" value="1"/>
</robot>
