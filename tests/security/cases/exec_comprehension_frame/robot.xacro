<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${[g.gi_frame.f_builtins for g in [(y for y in [1])]]}"/>
</robot>
