<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a><![CDATA[${1+1} $(arg nope)]]></a>
</robot>
