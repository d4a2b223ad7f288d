<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="count" params="n">
    <xacro:if value="${n &gt; 0}">
      <step n="${n}"/>
      <xacro:count n="${n - 1}"/>
    </xacro:if>
  </xacro:macro>
  <xacro:count n="3"/>
</robot>
