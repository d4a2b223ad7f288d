<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'list(map(vars, [type]))[0]'"/>
  <link name="$(eval ${p})"/>
</robot>
