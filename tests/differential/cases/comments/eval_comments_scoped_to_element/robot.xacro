<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <!-- xacro:eval-comments -->
  <!-- top ${1} -->
  <e>
    <!-- child not evaluated ${2} -->
  </e>
</robot>
