<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${(m := [1], [m := python.map(python.abs, m) for i in python.range(1000) for j in python.range(900)], python.len(python.list(m)))[-1]}"/>
</robot>
