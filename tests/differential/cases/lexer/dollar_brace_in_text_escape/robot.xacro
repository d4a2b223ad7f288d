<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="x" value="5"/>
  <a>$${x} is ${x}</a>
</robot>
