<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="fmt" value="'{0}'"/>
  <link name="${python.len(fmt.format(['x' * 1000000] * 450))}"/>
</robot>
