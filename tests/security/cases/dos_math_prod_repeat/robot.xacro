<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(math.prod([600, 'x' * 1000000]))}"/>
</robot>
