<?xml version="1.0"?>
<robot xmlns:foo="urn:one" xmlns:xacro="http://www.ros.org/wiki/xacro">
<foo:x/>
</robot>
