<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a/>
</robot>
