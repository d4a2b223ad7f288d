<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="old"><xacro:attribute name="name" value="new"/></link>
</robot>
