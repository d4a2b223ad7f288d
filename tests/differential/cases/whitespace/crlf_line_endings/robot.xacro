<?xml version="1.0"?>
<robot name="r">
  <a>x
y</a>
  <b/>
</robot>
