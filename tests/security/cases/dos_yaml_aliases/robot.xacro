<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(python.str(xacro.load_yaml('bomb.yaml')))}"/>
</robot>
