<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- if doc -->
  <xacro:if value="1"><a/></xacro:if>
  <!-- unless doc -->
  <xacro:unless value="0"><b/></xacro:unless>
</robot>
