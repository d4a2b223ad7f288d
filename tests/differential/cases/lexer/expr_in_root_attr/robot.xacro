<?xml version="1.0"?>
<robot name="${'r' + str(1+1)}" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <link name="l"/>
</robot>
