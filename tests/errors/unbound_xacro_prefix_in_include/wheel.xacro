<?xml version="1.0"?>
<robot>
  <xacro:macro name="wheel"/>
</robot>
