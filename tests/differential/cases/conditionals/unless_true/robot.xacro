<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:unless value="true">
    <kept/>
  </xacro:unless>
  <after/>
</robot>
