<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="$(env ROBOT_PREFIX)base"/>
</robot>
