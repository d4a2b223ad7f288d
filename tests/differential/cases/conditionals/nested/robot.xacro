<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:if value="1">
    <outer/>
    <xacro:if value="0"><never/></xacro:if>
    <xacro:unless value="0">
      <inner/>
    </xacro:unless>
  </xacro:if>
</robot>
