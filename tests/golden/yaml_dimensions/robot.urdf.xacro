<?xml version="1.0"?>
<!-- Every dimension comes from config/dimensions.yaml, so the same xacro
     describes several robot variants. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="yaml_bot">
  <xacro:property name="dims" value="${xacro.load_yaml('config/dimensions.yaml')}"/>
  <xacro:property name="base" value="${dims.base}"/>

  <link name="base_link">
    <visual>
      <geometry><box size="${base.length} ${base.width} ${base.height}"/></geometry>
    </visual>
  </link>

  <link name="mast_link">
    <visual>
      <origin xyz="0 0 ${dims.mast.height/2}"/>
      <geometry><cylinder radius="0.03" length="${dims.mast.height}"/></geometry>
    </visual>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="mast_link"/>
    <origin xyz="0 0 ${base.height/2}" rpy="0 ${dims.mast.tilt} 0"/>
  </joint>

  <xacro:macro name="lidar" params="sensors">
    <xacro:if value="${sensors}">
      <xacro:property name="s" value="${sensors[0]}"/>
      <link name="${s.name}_link"/>
      <joint name="${s.name}_joint" type="fixed">
        <parent link="base_link"/>
        <child link="${s.name}_link"/>
        <origin xyz="${' '.join(str(v) for v in s.xyz)}"/>
      </joint>
      <xacro:lidar sensors="${sensors[1:]}"/>
    </xacro:if>
  </xacro:macro>
  <xacro:lidar sensors="${dims.sensors}"/>
</robot>
