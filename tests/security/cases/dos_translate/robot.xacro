<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(('a' * 1000000).translate(python.dict([(97, 'b' * 1000)])))}"/>
</robot>
