<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="fmt" value="'{0.__init__.__globals__[os].environ}'"/>
  <link name="${fmt.format(xacro.tokenize)}"/>
</robot>
