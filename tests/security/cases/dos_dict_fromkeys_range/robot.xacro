<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.len(python.dict.fromkeys(python.type(python.range(0))(10**8)))}"/>
</robot>
