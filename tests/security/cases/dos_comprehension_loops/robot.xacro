<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len([1 for x in python.range(100000) for y in python.range(100000)])}"/>
</robot>
