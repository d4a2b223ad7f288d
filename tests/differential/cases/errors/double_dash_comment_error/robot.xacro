<robot name="r">
  <!-- a -- b -->
</robot>
