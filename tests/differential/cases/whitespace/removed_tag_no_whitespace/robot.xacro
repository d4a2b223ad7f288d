<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a><xacro:property name="p" value="1"/></a>
</robot>
