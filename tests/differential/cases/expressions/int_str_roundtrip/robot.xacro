<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${str(10) + str(2)}" w="${int('10') + 2}" y="${float('1e2')}"/>
</robot>
