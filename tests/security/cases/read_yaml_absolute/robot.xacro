<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${xacro.load_yaml('@SECRET_DIR@/secret.yaml')}"/>
</robot>
