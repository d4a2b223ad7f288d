<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${0 or 5}" b="${3 and 4}" c="${not 0}" d="${'' or 'empty'}" e="${True and False}"/>
</robot>
