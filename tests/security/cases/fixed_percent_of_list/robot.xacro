<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len('%s' % ([('x' * 1000000)] * 450,))}"/>
</robot>
