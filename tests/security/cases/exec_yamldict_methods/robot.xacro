<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${xacro.dotify(python.dict(a=1)).fromkeys([1])}"/>
</robot>
