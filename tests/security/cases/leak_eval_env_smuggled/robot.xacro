<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'env(&quot;@SECRET_ENV@&quot;)'"/>
  <link name="$(eval ${p})"/>
</robot>
