<?xml version="1.0"?>
<package format="3">
  <name>arm_parts</name>
  <version>1.0.0</version>
  <description>Shared arm parts</description>
  <maintainer email="parts@example.org">parts</maintainer>
  <license>BSD-3-Clause</license>
</package>
