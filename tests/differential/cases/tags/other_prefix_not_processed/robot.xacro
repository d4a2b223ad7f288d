<?xml version="1.0"?>
<robot name="r" xmlns:x="http://www.ros.org/wiki/xacro">
  <x:property name="p" value="1"/>
  <a v="${1+1}"/>
</robot>
