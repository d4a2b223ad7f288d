<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="$(eval true)" w="$(eval false or true)" y="$(eval True and 1)"/>
</robot>
