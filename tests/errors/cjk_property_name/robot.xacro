<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="长度" value="0.5"/>
  <link name="连杆"><visual><geometry><box size="${长度} ${宽度} 1"/></geometry></visual></link>
</robot>
