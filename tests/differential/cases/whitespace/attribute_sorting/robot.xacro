<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a zeta="1" alpha="2" Beta="3" m:x="4" xmlns:m="urn:m" _u="5"/>
</robot>
