<?xml version="1.0"?>
<!-- Tiny ROS-style package used by jacob's xacro tests (sample_urdfs/xacro_arm). -->
<package format="3">
  <name>jacob_sample_arm</name>
  <version>0.1.0</version>
  <description>A 4-DoF sample arm described with xacro, for testing xacro expansion,
    $(find ...) includes and package:// mesh references.</description>
  <maintainer email="jacob@example.com">jacob developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <exec_depend>xacro</exec_depend>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
