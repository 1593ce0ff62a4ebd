<?xml version="1.0"?>
<!--
  cartesian_gantry.urdf : a three-axis Cartesian gantry (prismatic x, y, z), for reach and
  prismatic statics checks.

  joint_x: prismatic along +x, [0, 0.8] m; joint_y: along +y, [-0.3, 0.3] m;
  joint_z: along +z, [-0.2, 0.2] m from 0.3 m up; tool 0.05 m below the ram (fixed joint,
  marker frame). Tool position in base_link: (x, y, 0.3 + z - 0.05); bounding box x [0, 0.8], y [-0.3, 0.3],
  z [0.05, 0.45]; max reach sqrt(0.8^2 + 0.3^2 + 0.45^2) = 0.96566 m (a corner).
  Inertias are solid boxes / a cylinder matching the collision geometry.
-->
<robot name="cartesian_gantry">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <mass value="10.0"/>
      <inertia ixx="0.535417" ixy="0" ixz="0" iyy="0.535417" iyz="0" izz="1.066667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.8 0.8 0.05"/></geometry>
    </collision>
  </link>

  <joint name="joint_x" type="prismatic">
    <parent link="base_link"/>
    <child link="x_carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.8" effort="200" velocity="1.0"/>
  </joint>

  <link name="x_carriage">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.010625" ixy="0" ixz="0" iyy="0.010625" iyz="0" izz="0.02"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 0.05"/></geometry>
    </collision>
  </link>

  <joint name="joint_y" type="prismatic">
    <parent link="x_carriage"/>
    <child link="y_carriage"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="0.3" effort="100" velocity="1.0"/>
  </joint>

  <link name="y_carriage">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0015625" ixy="0" ixz="0" iyy="0.0015625" iyz="0" izz="0.0025"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.05"/></geometry>
    </collision>
  </link>

  <joint name="joint_z" type="prismatic">
    <parent link="y_carriage"/>
    <child link="z_ram"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.2" upper="0.2" effort="100" velocity="0.5"/>
  </joint>

  <link name="z_ram">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.007725" ixy="0" ixz="0" iyy="0.007725" iyz="0" izz="0.00045"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry>
    </collision>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="z_ram"/>
    <child link="tool"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
  </joint>

  <link name="tool"/>
</robot>
