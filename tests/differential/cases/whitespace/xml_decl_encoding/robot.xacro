<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a>é</a>
</robot>
