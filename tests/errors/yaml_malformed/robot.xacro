<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="cfg" value="${xacro.load_yaml('config.yaml')}"/>
  <link name="l"><inertial><mass value="${cfg['mass']}"/></inertial></link>
</robot>
