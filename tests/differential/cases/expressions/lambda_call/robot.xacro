<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${(lambda x: x * 2)(21)}" b="${(lambda a, b=3: a + b)(1)}" c="${list(map(lambda v: v + 1, [1, 2]))}"/>
</robot>
