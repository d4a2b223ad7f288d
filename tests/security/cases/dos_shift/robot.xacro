<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${1 &lt;&lt; 10**9}"/>
</robot>
