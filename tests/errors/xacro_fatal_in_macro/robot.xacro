<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="wheel" params="radius">
    <xacro:if value="${radius &lt;= 0}">
      <xacro:property name="oops" value="${xacro.fatal('wheel radius must be positive')}" lazy_eval="false"/>
    </xacro:if>
    <link name="wheel"/>
  </xacro:macro>
  <xacro:wheel radius="-0.1"/>
</robot>
