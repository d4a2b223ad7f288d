<?xml version="1.0"?>
<!DOCTYPE robot [
  <!ENTITY len "0.5">
]>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a v="&len;">&len;</a>
</robot>
