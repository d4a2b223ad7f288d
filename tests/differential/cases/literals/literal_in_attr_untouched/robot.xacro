<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <c v="1e3" w="1.50" x="007"/>
</robot>
