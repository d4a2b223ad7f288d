<?xml version="1.0"?>
<robot name="r">
  <group name="arm">
    <chain base_link="a" tip_link="b"/>
  </group>
  <disable_collisions link1="a" link2="b" reason="Adjacent"/>
</robot>
