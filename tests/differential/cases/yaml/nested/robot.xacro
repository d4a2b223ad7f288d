<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="d" value="${xacro.load_yaml('data.yaml')}"/>
  <x v="${d.arm.joints[1].name}" w="${d.arm.joints[0]['limit']}" l="${len(d.arm.joints)}"/>
</robot>
