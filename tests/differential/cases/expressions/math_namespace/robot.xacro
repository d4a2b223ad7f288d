<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${math.pi}" b="${math.atan2(1, 1)}" c="${math.fabs(-3)}" d="${math.pow(2, 3)}" e="${math.isclose(1.0, 1.0)}"/>
</robot>
