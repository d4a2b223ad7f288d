<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="r">
  <xacro:macro name="down" params="n">
    <!-- level ${n} -->
    <xacro:if value="${n > 0}">
      <l n="${n}"/>
      <!-- before the call -->
      <xacro:down n="${n - 1}"/>
    </xacro:if>
  </xacro:macro>
  <!-- removed: directly before a xacro tag -->
  <xacro:down n="3"/>
  <after/>
</robot>