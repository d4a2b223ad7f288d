<?xml version="1.0"?>
<robot name="other" version="9" xmlns:xacro="http://www.ros.org/wiki/xacro">
<x/>
</robot>
