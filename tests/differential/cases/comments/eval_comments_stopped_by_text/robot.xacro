<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x>
  <!-- xacro:eval-comments -->
  <!-- on: ${1+1} -->
  text
  <!-- off: ${1+1} -->
  </x>
</robot>
