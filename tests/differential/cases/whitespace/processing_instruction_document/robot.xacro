<?xml version="1.0"?>
<?xml-stylesheet href="s.xsl" type="text/xsl"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a/>
</robot>
