<?xml version="1.0"?>
<!-- outside root -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- inside root -->
  <x/>
</robot>
<!-- after root -->
