<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="$(eval 1 + 2 * 3)" w="$(eval 7 / 2)" y="$(eval 2 ** 10)"/>
</robot>
