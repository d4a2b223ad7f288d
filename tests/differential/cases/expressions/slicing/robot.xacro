<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${[1, 2, 3, 4][1:3]}" b="${'abcdef'[::2]}" c="${'abc'[::-1]}" d="${[1, 2, 3][:]}"/>
</robot>
