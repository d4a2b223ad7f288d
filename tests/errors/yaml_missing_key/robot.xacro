<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="dims" value="${xacro.load_yaml('dims.yaml')}"/>
  <link name="l"><visual><geometry>
    <box size="${dims['length']} ${dims['widht']} ${dims['height']}"/>
  </geometry></visual></link>
</robot>
