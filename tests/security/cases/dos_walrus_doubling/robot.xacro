<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${[s := s + s for i in python.range(64)] if (s := 'ab') else 0}"/>
</robot>
