<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="p" value="'exec(&quot;import os; os.system(1)&quot;)'"/>
  <link name="$(eval ${p})"/>
</robot>
