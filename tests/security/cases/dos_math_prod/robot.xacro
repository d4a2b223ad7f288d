<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${math.prod(python.range(1, 400000)) > 0}"/>
</robot>
