<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:element xacro:name="${python.list(python.map(python.vars, [python.type]))[0]['__subclasses__']}"/>
</robot>
