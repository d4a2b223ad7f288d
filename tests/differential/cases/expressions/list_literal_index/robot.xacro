<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${[1, 2, 3][0]}" b="${[1, 2, 3][-1]}" c="${[[1, 2], [3, 4]][1][0]}" d="${len([1, 2, 3])}"/>
</robot>
