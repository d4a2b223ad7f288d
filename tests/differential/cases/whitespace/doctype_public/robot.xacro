<?xml version="1.0"?>
<!DOCTYPE robot PUBLIC "-//X//DTD R//EN" "robot.dtd">
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a/>
</robot>
