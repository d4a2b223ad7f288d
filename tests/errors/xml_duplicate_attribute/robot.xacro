<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <joint name="j" type="fixed" name="j2"/>
</robot>
