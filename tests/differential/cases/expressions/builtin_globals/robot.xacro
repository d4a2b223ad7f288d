<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${list('ab')}" b="${len('hello')}" c="${str(1.0)}" d="${float('2')}" e="${int('7')}" f="${int(3.9)}" g="${bool('')}" h="${min(3, 1, 2)}" i="${max([4, 9])}" j="${round(3.7)}" k="${True}" l="${False}"/>
</robot>
