<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${(x for x in [1]).gi_frame.f_back.f_globals}"/>
</robot>
