<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${[0 for s['**b'] in [1]]}"/>
  <xacro:insert_block name="b"/>
</robot>
