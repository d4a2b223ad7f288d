<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${pi}" b="${sin(0)}" c="${cos(pi)}" d="${radians(180)}" e="${degrees(pi / 2)}" f="${sqrt(16)}" g="${e}" h="${floor(2.7)}" i="${ceil(2.1)}"/>
</robot>
