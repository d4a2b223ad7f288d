<?xml version="1.0"?>
<robot xmlns="http://example.com/default" xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <a/>
</robot>
