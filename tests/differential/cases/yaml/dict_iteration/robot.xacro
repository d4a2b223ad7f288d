<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="d" value="${xacro.load_yaml('data.yaml')}"/>
  <x k="${list(d.keys())}" v="${[d[k] for k in d]}"/>
</robot>
