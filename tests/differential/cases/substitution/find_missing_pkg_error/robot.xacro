<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="$(find does_not_exist_pkg)"/>
</robot>
