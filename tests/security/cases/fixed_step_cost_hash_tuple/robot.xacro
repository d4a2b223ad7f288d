<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len([python.hash(T) for i in python.range(3000)]) if (T := (0,) * 500000) else 0}"/>
</robot>
