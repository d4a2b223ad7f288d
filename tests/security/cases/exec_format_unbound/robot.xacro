<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="fmt" value="'{0.__globals__}'"/>
  <link name="${python.str.format(fmt, xacro.tokenize)}"/>
</robot>
