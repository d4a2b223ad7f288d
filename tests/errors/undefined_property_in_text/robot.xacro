<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="plugin_rate" value="50"/>
  <gazebo>
    <update_rate>${plugin_rat}</update_rate>
  </gazebo>
</robot>
