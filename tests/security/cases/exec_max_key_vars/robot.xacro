<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${python.max([python.type], **python.dict([('key', python.vars)]))}"/>
</robot>
