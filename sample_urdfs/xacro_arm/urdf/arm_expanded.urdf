<?xml version="1.0"?>
<!--
  GENERATED FILE, do not edit by hand.
  The plain URDF that urdf/arm.urdf.xacro (package jacob_sample_arm) expands to with
  default args (prefix='', upper_len=0.35, fore_len=0.30). Generated with PyPI xacro's
  xacro.process_file, $(find jacob_sample_arm) resolved to the package directory, by
  sample_urdfs/xacro_arm/generate_expanded.py.
-->
<robot name="jacob_sample_arm">
  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.05"/>
      <mass value="2.0"/>
      <inertia ixx="0.004116666666666668" ixy="0" ixz="0" iyy="0.004116666666666668" iyz="0" izz="0.004900000000000001"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.05"/>
      <geometry>
        <mesh filename="package://jacob_sample_arm/meshes/base.stl"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.05"/>
      <geometry>
        <cylinder length="0.1" radius="0.07"/>
      </geometry>
    </collision>
  </link>
  <joint name="column_joint" type="revolute">
    <parent link="base_link"/>
    <child link="column"/>
    <origin rpy="0 0 0" xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/>
    <limit effort="60" lower="-3.0" upper="3.0" velocity="2.0"/>
    <dynamics damping="0.2" friction="0.05"/>
  </joint>
  <link name="column">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.075"/>
      <mass value="1.5"/>
      <inertia ixx="0.00375" ixy="0" ixz="0" iyy="0.00375" iyz="0" izz="0.0018750000000000004"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.075"/>
      <geometry>
        <mesh filename="package://jacob_sample_arm/meshes/segment.stl" scale="0.1 0.1 0.15"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.075"/>
      <geometry>
        <cylinder length="0.15" radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="upper_arm_joint" type="revolute">
    <parent link="column"/>
    <child link="upper_arm"/>
    <origin rpy="0 0 0" xyz="0 0 0.15"/>
    <axis xyz="0 1 0"/>
    <limit effort="60" lower="-2.0" upper="2.0" velocity="2.0"/>
    <dynamics damping="0.2" friction="0.05"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.175"/>
      <mass value="1.2"/>
      <inertia ixx="0.012729999999999998" ixy="0" ixz="0" iyy="0.012729999999999998" iyz="0" izz="0.00096"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.175"/>
      <geometry>
        <mesh filename="package://jacob_sample_arm/meshes/segment.stl" scale="0.08 0.08 0.35"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.175"/>
      <geometry>
        <cylinder length="0.35" radius="0.04"/>
      </geometry>
    </collision>
  </link>
  <joint name="forearm_joint" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin rpy="0 0 0" xyz="0 0 0.35"/>
    <axis xyz="0 1 0"/>
    <limit effort="30" lower="-2.8" upper="2.8" velocity="2.0"/>
    <dynamics damping="0.2" friction="0.05"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.15"/>
      <mass value="0.8"/>
      <inertia ixx="0.006245" ixy="0" ixz="0" iyy="0.006245" iyz="0" izz="0.0004900000000000001"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.15"/>
      <geometry>
        <mesh filename="package://jacob_sample_arm/meshes/segment.stl" scale="0.07 0.07 0.3"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.15"/>
      <geometry>
        <cylinder length="0.3" radius="0.035"/>
      </geometry>
    </collision>
  </link>
  <joint name="wrist_joint" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin rpy="0 0 0" xyz="0 0 0.3"/>
    <axis xyz="0 1 0"/>
    <limit effort="10" lower="-2.8" upper="2.8" velocity="3.0"/>
    <dynamics damping="0.2" friction="0.05"/>
  </joint>
  <link name="wrist">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
      <mass value="0.3"/>
      <inertia ixx="0.00022750000000000003" ixy="0" ixz="0" iyy="0.00022750000000000003" iyz="0" izz="0.00013499999999999997"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
      <geometry>
        <mesh filename="package://jacob_sample_arm/meshes/segment.stl" scale="0.06 0.06 0.08"/>
      </geometry>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0.04"/>
      <geometry>
        <cylinder length="0.08" radius="0.03"/>
      </geometry>
    </collision>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="wrist"/>
    <child link="tool"/>
    <origin rpy="0 0 0" xyz="0 0 0.13"/>
  </joint>
  <link name="tool"/>
</robot>
