<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:element xacro:name="gz:plugin" xmlns:gz="urn:gz"/>
</robot>
