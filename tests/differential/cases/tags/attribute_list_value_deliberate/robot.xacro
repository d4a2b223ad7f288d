<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link><xacro:attribute name="a" value="${[1, 2]}"/></link>
</robot>
