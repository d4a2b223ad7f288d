<?xml version="1.0"?>
<robot xmlns:gz="http://gazebosim.org/schema" xmlns:xacro="http://www.ros.org/wiki/xacro">
<gz:plugin/>
</robot>
