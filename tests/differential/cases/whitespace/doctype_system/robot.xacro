<?xml version="1.0"?>
<!DOCTYPE robot SYSTEM "robot.dtd">
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a/>
</robot>
