<?xml version="1.0"?>
<!-- before root -->
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x/>
</robot>
<!-- after root -->
