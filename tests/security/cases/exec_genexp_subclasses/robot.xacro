<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.list(c for c in ''.__class__.__mro__[1].__subclasses__())}"/>
</robot>
