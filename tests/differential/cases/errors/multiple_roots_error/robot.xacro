<robot name="a"/>
<robot name="b"/>
