<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:include filename="none.xacro" ns="s" optional="true"/>
  <link name="${[0 for s['big'] in [['x' * 1000000] * 300]]}${python.len(python.str(s))}"/>
</robot>
