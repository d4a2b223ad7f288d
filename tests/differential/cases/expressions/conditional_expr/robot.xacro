<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${'yes' if 1 &gt; 0 else 'no'}" b="${'yes' if 0 else 'no'}" c="${1 if None else 2}"/>
</robot>
