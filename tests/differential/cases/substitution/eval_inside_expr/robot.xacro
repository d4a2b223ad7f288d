<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${$(eval 2 + 3) * 10}"/>
</robot>
