<?xml version="1.0" encoding="UTF-8"?>
<!-- MoveIt semantic description: groups, named poses and disabled collision
     pairs. Only the repeated parts are macros; the rest passes through. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="three_dof_arm">
  <xacro:arg name="arm_id" default="arm"/>
  <xacro:property name="arm_id" value="$(arg arm_id)"/>
  <xacro:property name="joints" value="${['base_yaw', 'shoulder_pitch', 'elbow_pitch']}"/>

  <group name="${arm_id}">
    <chain base_link="base_link" tip_link="wrist_link"/>
  </group>
  <group name="${arm_id}_hand">
    <link name="wrist_link"/>
  </group>

  <xacro:macro name="pose" params="name values">
    <group_state name="${name}" group="${arm_id}">
      <xacro:macro name="joint_values" params="names values">
        <xacro:if value="${names}">
          <joint name="${names[0]}" value="${values[0]}"/>
          <xacro:joint_values names="${names[1:]}" values="${values[1:]}"/>
        </xacro:if>
      </xacro:macro>
      <xacro:joint_values names="${joints}" values="${values}"/>
    </group_state>
  </xacro:macro>
  <xacro:pose name="home" values="${[0, 0, 0]}"/>
  <xacro:pose name="ready" values="${[0, -pi/4, pi/2]}"/>

  <end_effector name="hand" parent_link="wrist_link" group="${arm_id}_hand" parent_group="${arm_id}"/>
  <virtual_joint name="virtual_joint" type="fixed" parent_frame="world" child_link="world"/>

  <disable_collisions link1="base_link" link2="shoulder_link" reason="Adjacent"/>
  <disable_collisions link1="shoulder_link" link2="elbow_link" reason="Adjacent"/>
  <disable_collisions link1="elbow_link" link2="wrist_link" reason="Adjacent"/>
  <disable_collisions link1="base_link" link2="elbow_link" reason="Never"/>
</robot>
