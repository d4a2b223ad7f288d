<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len([s.count('b') for i in python.range(20000)]) if (s := 'a' * 1000000) else 0}"/>
</robot>
