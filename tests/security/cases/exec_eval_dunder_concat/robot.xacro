<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'str.format(&quot;{0._&quot; + &quot;_globals_&quot; + &quot;_}&quot;, find)'"/>
  <link name="$(eval ${p})"/>
</robot>
