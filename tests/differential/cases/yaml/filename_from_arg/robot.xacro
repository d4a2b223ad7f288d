<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="cfg" default="data.yaml"/>
  <x v="${xacro.load_yaml('$(arg cfg)').a}"/>
</robot>
