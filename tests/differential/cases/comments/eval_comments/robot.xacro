<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="p" value="42"/>
  <!-- xacro:eval-comments -->
  <!-- p is ${p} -->
  <!-- p*2 is ${p*2} -->
</robot>
