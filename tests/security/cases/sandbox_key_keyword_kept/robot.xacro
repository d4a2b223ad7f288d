<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.dict(key=5)['key'] + 1}"/>
</robot>
