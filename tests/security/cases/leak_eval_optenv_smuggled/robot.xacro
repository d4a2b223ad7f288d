<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'optenv(&quot;@SECRET_ENV@&quot;, &quot;fallback&quot;)'"/>
  <link name="$(eval ${p})"/>
</robot>
