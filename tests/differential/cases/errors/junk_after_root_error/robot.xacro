<robot name="r"/>
junk
