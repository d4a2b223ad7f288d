<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="configure" params="value">
    <!-- defined in the caller's scope, past the include's namespace -->
    <xacro:property name="picked" value="${value * 3}" scope="parent"/>
  </xacro:macro>
</robot>
