<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:include filename="@SECRET_DIR@/nothing_by_this_name_*.xacro"/>
  <link name="base"/>
</robot>
