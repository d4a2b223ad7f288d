<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${xacro.abs_filename('a.stl')}" w="${xacro.abs_filename('/abs/b.stl')}"/>
</robot>
