<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.list(python.range(10**10))}"/>
</robot>
