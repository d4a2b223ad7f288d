<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${(lambda f=python.vars: f(python.type))()}"/>
</robot>
