<?xml version="1.0"?>
<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="links" params="items">
    <xacro:if value="${items}">
      <link name="${items[0].name}" len="${items[0].len}"/>
      <xacro:links items="${items[1:]}"/>
    </xacro:if>
  </xacro:macro>
  <xacro:links items="${xacro.load_yaml('data.yaml')}"/>
</robot>
