<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${(w := 3) * 2}"/>
  <y v="${w}"/>
</robot>
