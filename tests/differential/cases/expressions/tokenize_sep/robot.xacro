<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${xacro.tokenize('a|b||c', sep='|', skip_empty=False)}" w="${xacro.tokenize('1:2', ':')}"/>
</robot>
