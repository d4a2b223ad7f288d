<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x>
    <!-- kept before attribute -->
    <xacro:attribute name="a" value="1"/>
  </x>
</robot>
