<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len([0.5 in r for i in python.range(3000)]) if (r := python.range(500000)) else 0}"/>
</robot>
