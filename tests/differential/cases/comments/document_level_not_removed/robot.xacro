<?xml version="1.0"?>
<!-- xacro:eval-comments -->
<!-- ${1} -->
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="1"/>
</robot>
