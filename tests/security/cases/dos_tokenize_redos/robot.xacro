<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${xacro.tokenize('a' * 40, 'x]|(a|aa)+c|[x')}"/>
</robot>
