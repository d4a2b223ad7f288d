<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:property name="fmt" value="'{f.__globals__[re].sys.modules}'"/>
  <link name="${fmt.format_map(python.dict(f=xacro.tokenize))}"/>
</robot>
