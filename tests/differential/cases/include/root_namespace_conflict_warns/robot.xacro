<?xml version="1.0"?>
<robot name="r" xmlns:foo="urn:one" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="inc.xacro"/>
</robot>
