<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'__import__(&quot;os&quot;).system(&quot;touch @CANARY@&quot;)'"/>
  <link name="$(eval ${p})"/>
</robot>
