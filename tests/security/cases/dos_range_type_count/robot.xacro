<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.type(python.range(0))(10**18).count(0.5)}"/>
</robot>
