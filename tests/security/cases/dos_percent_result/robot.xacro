<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(('%s' * 1000) % (('x' * 1000000,) * 1000))}"/>
</robot>
