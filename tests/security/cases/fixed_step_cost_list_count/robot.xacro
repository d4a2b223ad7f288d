<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len([L.count(1) for i in python.range(3000)]) if (L := [0] * 500000) else 0}"/>
</robot>
