<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${'ab' + 'cd'}" b="${'ab' * 3}" c="${'b' in 'abc'}" d="${'%.3f' % 3.14159}" e="${'%d-%s' % (1, 'a')}"/>
</robot>
