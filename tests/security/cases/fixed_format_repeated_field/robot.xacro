<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len((('{0' + '%c' % 125) * 450).format('x' * 1000000))}"/>
</robot>
