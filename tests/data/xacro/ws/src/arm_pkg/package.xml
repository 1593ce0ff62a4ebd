<?xml version="1.0"?>
<package format="3">
  <name>arm_pkg</name>
  <version>0.1.0</version>
  <description>Two-link test arm for jacob's xacro tests.</description>
  <maintainer email="jacob@example.com">jacob</maintainer>
  <license>BSD-3-Clause</license>
</package>
