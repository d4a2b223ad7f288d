<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.dict.pop(s, '__builtins__')}"/>
  <link name="${python.str([open, getattr, globals, exec])}"/>
</robot>
