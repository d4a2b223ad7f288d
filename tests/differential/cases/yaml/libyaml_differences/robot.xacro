<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="data" value="${xacro.load_yaml('data.yaml')}"/>
  <x all="${data}" empty="${data['empty']}"/>
</robot>
