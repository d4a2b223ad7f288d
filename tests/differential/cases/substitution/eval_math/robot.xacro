<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="$(eval pi)" w="$(eval e * 2)" y="$(eval tau / 2)"/>
</robot>
