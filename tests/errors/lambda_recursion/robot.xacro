<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="fact" value="${lambda n: n * fact(n - 1)}"/>
  <link name="l_${fact(5)}"/>
</robot>
