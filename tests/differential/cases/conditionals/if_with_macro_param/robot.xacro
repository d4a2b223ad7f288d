<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="m" params="n">
    <xacro:if value="${n % 2 == 0}"><even n="${n}"/></xacro:if>
    <xacro:unless value="${n % 2 == 0}"><odd n="${n}"/></xacro:unless>
  </xacro:macro>
  <xacro:m n="1"/>
  <xacro:m n="2"/>
</robot>
