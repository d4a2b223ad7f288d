<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <a>&amp; &lt; &gt; " ' &#65;&#x42;</a>
</robot>
