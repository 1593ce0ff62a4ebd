<?xml version="1.0"?>
<!--
  broken/cycle.urdf : DEFECT: the kinematic graph is a cycle link_a -> link_b -> link_c -> link_a
  (joints joint_ab, joint_bc, joint_ca), so there is no root link.
  Otherwise a valid small arm; used by lint tests.
-->
<robot name="cycle">
  <link name="link_a">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <link name="link_b">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <link name="link_c">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.0076" ixy="0" ixz="0" iyy="0.0076" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="joint_ab" type="revolute">
    <parent link="link_a"/>
    <child link="link_b"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="2.0"/>
  </joint>
  <joint name="joint_bc" type="revolute">
    <parent link="link_b"/>
    <child link="link_c"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="2.0"/>
  </joint>
  <joint name="joint_ca" type="revolute">
    <parent link="link_c"/>
    <child link="link_a"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="40" velocity="2.0"/>
  </joint>
</robot>
