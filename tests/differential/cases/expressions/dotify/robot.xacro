<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x v="${xacro.dotify(dict(a=1, b=dict(c=2))).b.c}" w="${xacro.dotify(dict(a=1)).a}"/>
</robot>
