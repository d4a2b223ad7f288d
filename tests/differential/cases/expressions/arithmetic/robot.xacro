<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${1+2*3}" b="${(1+2)*3}" c="${2**10}" d="${-7 % 3}" e="${7 % -3}" f="${-2**2}" g="${2**-1}" h="${5 - -5}"/>
</robot>
