<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="cycle">
  <xacro:property name="l" value="${[1]}"/>
  <xacro:property name="d" value="${dict(a=1)}"/>
  <a list="${l.append(l) or l}" dict="${d.update(b=d) or d}" both="${[l, d, l]}"/>
</robot>
