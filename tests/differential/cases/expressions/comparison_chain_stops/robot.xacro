<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="chain">
  <xacro:property name="items" value="${[1]}"/>
  <!-- a chain stops at its first false comparison: the rest is never evaluated -->
  <a undefined="${1 &lt; 0 &lt; missing}" attribute="${2 &gt; 3 &gt; missing.size}"/>
  <b effect="${1 &lt; 0 &lt; (items.append(5) or 9)}" items="${items}"/>
  <c effect="${0 &lt; 1 &lt; (items.append(6) or 9)}" items="${items}"/>
  <d filtered="${[x for x in [1, 2, 3] if 1 &lt; x &lt; 3 &gt; missing_too] if False else [x for x in [1, 2, 3] if 2 &lt; x &lt; 1 &lt; missing]}"/>
  <e in="${'a' in 'b' in missing}" eq="${items == [] == missing}"/>
</robot>
