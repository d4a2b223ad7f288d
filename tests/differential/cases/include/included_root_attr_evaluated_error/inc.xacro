<?xml version="1.0"?>
<robot name="${undefined_here}" xmlns:xacro="http://www.ros.org/wiki/xacro">
<x/>
</robot>
