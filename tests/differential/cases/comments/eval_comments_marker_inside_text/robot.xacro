<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- please xacro:eval-comments now -->
  <!-- ${3*3} -->
</robot>
