<?xml version="1.0"?>
<!-- Not inside arm_pkg: $(find arm_pkg) needs an explicit mapping, a search root or the environment. -->
<robot name="standalone" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find arm_pkg)/urdf/link_macro.xacro"/>
  <link name="base"/>
  <xacro:arm_link name="tool" length="0.2"/>
  <joint name="fixed" type="fixed">
    <parent link="base"/>
    <child link="tool"/>
  </joint>
</robot>
