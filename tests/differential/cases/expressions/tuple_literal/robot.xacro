<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${(1, 2)}" b="${(1,)}" c="${()}" d="${(1, 2)[1]}"/>
</robot>
