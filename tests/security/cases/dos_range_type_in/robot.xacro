<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${0.5 in python.type(python.range(0))(10**18)}"/>
</robot>
