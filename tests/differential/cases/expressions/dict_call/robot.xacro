<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${dict(a=1, b='x')}" b="${dict(a=1)['a']}" c="${list(dict(a=1, b=2).keys())}"/>
</robot>
