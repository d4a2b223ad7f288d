<?xml version="1.0"?>
<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="parts">
  <xacro:property name="items" value="${[0]}"/>
  <!-- the parts of a text are written once all are evaluated: later parts change earlier lists -->
  <a v="${items}${items.append(1) or ''}" w="${items} $(arg tag) ${items.pop() or 'x'}"/>
  <b>${items}: ${items.extend([7, 8]) or len(items)}</b>
</robot>
