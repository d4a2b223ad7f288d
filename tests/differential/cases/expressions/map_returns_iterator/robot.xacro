<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${list(map(str, [1, 2]))}"/>
</robot>
