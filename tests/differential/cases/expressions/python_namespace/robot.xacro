<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${python.abs(-2)}" b="${python.sum([1, 2, 3])}" c="${python.sorted([3, 1, 2])}" d="${list(python.zip([1, 2], [3, 4]))}" e="${list(python.enumerate([7]))}" f="${python.any([0, 1])}" g="${python.all([])}" h="${python.len([1])}"/>
</robot>
