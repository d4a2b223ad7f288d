<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${[(i, j) for i in [1, 2] for j in [3, 4]]}" b="${min(i * i for i in [3, 2, 5])}"/>
</robot>
