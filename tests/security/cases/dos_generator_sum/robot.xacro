<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.sum(x for x in python.range(10**5) for y in python.range(10**5))}"/>
</robot>
