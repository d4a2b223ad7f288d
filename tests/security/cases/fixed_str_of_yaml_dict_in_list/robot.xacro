<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(python.str([xacro.dotify(python.dict(a=['x' * 1000000] * 300))]))}"/>
</robot>
