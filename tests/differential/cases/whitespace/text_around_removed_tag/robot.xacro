<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a>text<xacro:property name="p" value="1"/>more</a>
</robot>
