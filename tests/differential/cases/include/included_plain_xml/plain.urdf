<robot>
  <link name="plain"/>
</robot>
