<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <link name="${(_xk_call := lambda f, *a: f(*a), python.vars(python.str))}"/>
</robot>
