<?xml version="1.0"?>
<!--
  mjcf_arm_twin.urdf : the URDF twin of mjcf_arm.xml (same names, placements, inertias and
  effort limits), so the two must give the same Jacobians in every reference.
-->
<robot name="mjcf_arm">
  <link name="base_link">
    <inertial><origin xyz="0 0 0.05"/><mass value="2.0"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/><child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.8" upper="2.8" effort="60" velocity="2"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0 0 0.15"/><mass value="1.8"/><inertia ixx="0.014" ixy="0" ixz="0" iyy="0.014" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 0 0.3" rpy="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="30" velocity="2"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.12 0 0"/><mass value="1.4"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.007" iyz="0" izz="0.007"/></inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="12" velocity="2"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.9"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="joint4" type="prismatic">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" effort="80" velocity="0.5"/>
  </joint>
  <link name="link4">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.4"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0004"/></inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="link4"/><child link="tool"/>
    <origin xyz="0.1 0 0.05" rpy="0 0.5 0.2"/>
  </joint>
  <link name="tool"/>
</robot>
