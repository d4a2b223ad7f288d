<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${math.lcm(*python.range(1, 200000)) > 0}"/>
</robot>
