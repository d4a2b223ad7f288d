<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(python.sum([[0] * 500000] * 300, []))}"/>
</robot>
