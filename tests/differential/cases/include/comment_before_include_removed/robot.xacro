<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- about the include -->
  <xacro:include filename="inc.xacro"/>

  <!-- kept: separated by a blank line -->

  <xacro:include filename="inc.xacro"/>
</robot>
