<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- a comment with ${x} and $(arg y) -->
  <link name="l"/>
  <!--no spaces-->
  <!--
    multi
    line
  -->
</robot>
