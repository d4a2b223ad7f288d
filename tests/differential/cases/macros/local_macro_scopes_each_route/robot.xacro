<?xml version="1.0"?>
<robot name="scopes" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="inner"><link name="global_inner"/></xacro:macro>
  <xacro:property name="blk">
    <xacro:macro name="inner"><link name="from_block_property"/></xacro:macro>
  </xacro:property>

  <!-- each outer macro defines its own 'inner' in a different way and calls it -->
  <xacro:macro name="by_if">
    <xacro:if value="true"><xacro:macro name="inner"><link name="by_if"/></xacro:macro></xacro:if>
    <xacro:inner/>
  </xacro:macro>
  <xacro:macro name="by_nested_element">
    <group><xacro:macro name="inner"><link name="by_nested_element"/></xacro:macro></group>
    <xacro:inner/>
  </xacro:macro>
  <xacro:macro name="by_include">
    <xacro:include filename="inner.xacro"/>
    <xacro:inner/>
  </xacro:macro>
  <xacro:macro name="by_block_property">
    <xacro:insert_block name="blk"/>
    <xacro:inner/>
  </xacro:macro>
  <xacro:macro name="by_element">
    <xacro:element xacro:name="xacro:macro" name="inner"><link name="by_element"/></xacro:element>
    <xacro:inner/>
  </xacro:macro>
  <!-- a body that defines nothing shares its caller's macros -->
  <xacro:macro name="plain"><xacro:inner/></xacro:macro>

  <xacro:by_if/><xacro:inner/>
  <xacro:by_nested_element/><xacro:inner/>
  <xacro:by_include/><xacro:inner/>
  <xacro:by_block_property/><xacro:inner/>
  <xacro:by_element/><xacro:inner/>
  <xacro:plain/>
</robot>
