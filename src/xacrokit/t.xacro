<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
<xacro:include filename="nothere.xacro"/></robot>
