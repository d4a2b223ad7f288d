<?xml version="1.0"?>
<sdf version="1.6">
  <model name="m">
    <static>true</static>
    <link name="l"><pose>0 0 0 0 0 0</pose></link>
  </model>
</sdf>
