<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${__builtins__['open']('@SECRET_DIR@/secret.txt').read()}"/>
</robot>
