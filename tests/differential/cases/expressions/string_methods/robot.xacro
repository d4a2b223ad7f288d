<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${'abc'.upper()}" b="${'a,b,c'.split(',')}" c="${'-'.join(['x', 'y'])}" d="${'  pad  '.strip()}" e="${'abc'.replace('b', 'B')}" f="${'x'.center(5, '*')}"/>
</robot>
