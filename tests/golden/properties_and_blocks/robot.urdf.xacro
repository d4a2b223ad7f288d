<?xml version="1.0"?>
<!-- Property blocks, lazy evaluation, string formatting and escaping: the
     less common features a real description uses now and then. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="feature_bot">
  <!-- a property block: a piece of XML stored under a name -->
  <xacro:property name="default_origin">
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </xacro:property>
  <!-- lazy_eval="false": computed once, here, with the value height has now -->
  <xacro:property name="height" value="0.5"/>
  <xacro:property name="half_height" value="${height/2}" lazy_eval="false"/>
  <xacro:property name="height" value="0.8"/>
  <xacro:property name="label" value="bot-${'%03d' % 7}"/>

  <link name="base_link">
    <visual>
      <xacro:insert_block name="default_origin"/>
      <geometry><box size="0.2 0.2 ${height}"/></geometry>
    </visual>
  </link>
  <link name="top_link">
    <inertial>
      <xacro:insert_block name="default_origin"/>
      <mass value="${max(0.1, min(2.0, height * 2))}"/>
      <inertia ixx="${python.abs(-0.01)}" ixy="0" ixz="0" iyy="${round(0.0123456, 4)}" iyz="0" izz="${int(7.9)}"/>
    </inertial>
  </link>
  <joint name="top_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="top_link"/>
    <origin xyz="0 0 ${half_height}"/>
    <limit lower="0" upper="${height - half_height}" effort="10" velocity="0.1"/>
  </joint>

  <!-- xacro:eval-comments: the next comment is evaluated -->
  <!-- robot ${label}: height ${height} m, joint travel ${height - half_height} m -->
  <gazebo>
    <!-- evaluation of comments stops at the first element: ${label} stays -->
    <plugin name="label" filename="libnoop.so">
      <text>$${not_evaluated} and ${label}</text>
      <upper>${label.upper()}</upper>
    </plugin>
  </gazebo>
</robot>
