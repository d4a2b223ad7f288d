<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len((0).to_bytes(600000000, 'big'))}"/>
</robot>
