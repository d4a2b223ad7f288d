<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${python.range(3)}" b="${list(python.range(1, 7, 2))}"/>
</robot>
