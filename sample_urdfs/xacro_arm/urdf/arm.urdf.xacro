<?xml version="1.0"?>
<!--
  arm.urdf.xacro : 4-DoF sample arm (yaw / pitch / pitch / pitch) of package
  jacob_sample_arm, for testing xacro expansion.
  Args (defaults): prefix="" , upper_len=0.35 m, fore_len=0.30 m.
  Dimensions: base 0.10 m, shoulder column 0.15 m, upper arm upper_len,
  forearm fore_len, wrist 0.08 m, tool frame 0.05 m past the wrist link.
  At q = 0 the arm points straight up. Meshes: meshes/base.stl, meshes/segment.stl.
  urdf/arm_expanded.urdf is the result of expanding this file with default args.
-->
<robot name="jacob_sample_arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="upper_len" default="0.35"/>
  <xacro:arg name="fore_len" default="0.30"/>

  <xacro:property name="prefix" value="$(arg prefix)"/>
  <xacro:property name="upper_len" value="$(arg upper_len)"/>
  <xacro:property name="fore_len" value="$(arg fore_len)"/>
  <xacro:property name="base_len" value="0.10"/>
  <xacro:property name="column_len" value="0.15"/>
  <xacro:property name="wrist_len" value="0.08"/>

  <xacro:include filename="$(find jacob_sample_arm)/urdf/macros.xacro"/>

  <link name="${prefix}base_link">
    <xacro:cylinder_inertial mass="2.0" radius="0.07" length="${base_len}"/>
    <visual>
      <origin xyz="0 0 ${base_len / 2}" rpy="0 0 0"/>
      <geometry>
        <mesh filename="package://jacob_sample_arm/meshes/base.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin xyz="0 0 ${base_len / 2}" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="${base_len}"/>
      </geometry>
    </collision>
  </link>

  <xacro:arm_segment prefix="${prefix}" name="column" parent="base_link" offset="${base_len}"
                     axis="0 0 1" length="${column_len}" radius="0.05" mass="1.5" effort="60"
                     lower="-3.0" upper="3.0"/>
  <xacro:arm_segment prefix="${prefix}" name="upper_arm" parent="column" offset="${column_len}"
                     axis="0 1 0" length="${upper_len}" radius="0.04" mass="1.2" effort="60"
                     lower="-2.0" upper="2.0"/>
  <xacro:arm_segment prefix="${prefix}" name="forearm" parent="upper_arm" offset="${upper_len}"
                     axis="0 1 0" length="${fore_len}" radius="0.035" mass="0.8" effort="30"/>
  <xacro:arm_segment prefix="${prefix}" name="wrist" parent="forearm" offset="${fore_len}"
                     axis="0 1 0" length="${wrist_len}" radius="0.03" mass="0.3" effort="10"
                     velocity="3.0"/>

  <joint name="${prefix}tool_joint" type="fixed">
    <parent link="${prefix}wrist"/>
    <child link="${prefix}tool"/>
    <origin xyz="0 0 ${wrist_len + 0.05}" rpy="0 0 0"/>
  </joint>
  <link name="${prefix}tool"/>
</robot>
