<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${(g := [1], [g := (x for x in g) for i in python.range(1000) for j in python.range(900)], python.len(python.list(g)))[-1]}"/>
</robot>
