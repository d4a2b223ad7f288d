<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="$(arg a)" b="$(arg b)" c="$(arg c)"/>
</robot>
