<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${undefined_thing + 1}"/>
</robot>
