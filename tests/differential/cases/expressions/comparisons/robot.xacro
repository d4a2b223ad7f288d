<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <x a="${1 &lt; 2}" b="${2 &lt;= 1}" c="${1 == 1.0}" d="${'a' != 'b'}" e="${1 &lt; 2 &lt; 3}" f="${3 &gt; 2 &gt; 2}"/>
</robot>
