<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'open(&quot;@SECRET_DIR@/secret.txt&quot;).read()'"/>
  <link name="$(eval ${p})"/>
</robot>
