<?xml version="1.0"?>
<robot name="scoped" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- each tag below is met several times in one run: once read in full, then from its note -->
  <xacro:include filename="config.xacro" ns="cfg"/>
  <xacro:property name="base" value="10"/>
  <xacro:macro name="leg" params="side n">
    <xacro:property name="offset" value="${base * n}" scope="parent"/>
    <xacro:property name="last_side" value="${side}" scope="global"/>
    <xacro:property name="eager" value="${side}_${n}" lazy_eval="false"/>
    <xacro:property name="lazy" value="${side}_${n}_lazy" lazy_eval="true"/>
    <link name="${eager}" lazy="${lazy}"/>
    <xacro:cfg.configure value="${n}"/>
  </xacro:macro>
  <xacro:leg side="left" n="1"/>
  <joint name="after_left" offset="${offset}" last="${last_side}" seen="${picked}"/>
  <xacro:leg side="right" n="2"/>
  <joint name="after_right" offset="${offset}" last="${last_side}" seen="${picked}"/>
  <xacro:leg side="rear" n="3"/>
  <joint name="after_rear" offset="${offset}" last="${last_side}" seen="${picked}"/>
</robot>
