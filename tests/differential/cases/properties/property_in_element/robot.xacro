<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="a">
    <xacro:property name="inner" value="5"/>
  </link>
  <b v="${inner}"/>
</robot>
