<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="k" value="10"/>
  <x a="${[v * k for v in [1, 2]]}" b="${(lambda: k + 1)()}"/>
</robot>
