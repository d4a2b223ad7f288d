<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="f" value="'{0:>999999999}'"/>
  <link name="${f.format(1)}"/>
</robot>
