<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${[i * 2 for i in [1, 2, 3]]}" b="${[i for i in [1, 2, 3, 4] if i % 2]}" c="${[c.upper() for c in 'ab']}"/>
</robot>
