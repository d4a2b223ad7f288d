<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${python.sorted(python.set([3, 1, 3]))}" b="${python.tuple([1, 2])}" c="${list(python.reversed([1, 2]))}" d="${python.divmod(7, 2)}" e="${python.repr('a')}" f="${python.ord('A')}" g="${python.type(1)}" h="${python.isinstance(1, int)}"/>
</robot>
