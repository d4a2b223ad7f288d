<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(python.str((d := [], [d := [d] for i in python.range(400000)])[1][-1]))}"/>
</robot>
