<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="$(eval len)" w="$(eval abs)" y="$(eval list)"/>
</robot>
