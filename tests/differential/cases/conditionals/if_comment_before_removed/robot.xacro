<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- before if -->
  <xacro:if value="1"><a/></xacro:if>
  <!-- before false if -->
  <xacro:if value="0"><b/></xacro:if>
  <end/>
</robot>
