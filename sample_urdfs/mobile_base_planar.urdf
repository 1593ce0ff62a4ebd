<?xml version="1.0"?>
<!--
  mobile_base_planar.urdf : a mobile manipulator whose base moves on the floor through a URDF
  "planar" joint (base_joint, normal axis z: x, y, yaw), carrying a 3-DoF arm; for planar-joint
  tests (Pinocchio: planar joint nq 4, nv 3; whole model nq = 7, nv = 6).
  Base: box 0.50 x 0.40 x 0.20 m, 20 kg, origin at floor level, arm mounted on top at
  (0.10, 0, 0.20). Arm: arm_yaw_joint (z), arm_shoulder_joint (y), arm_elbow_joint (y);
  column 0.20 m, upper arm 0.35 m, forearm 0.30 m; leaf frame `tool` at the forearm end.
-->
<robot name="mobile_base_planar">

  <link name="world"/>

  <joint name="base_joint" type="planar">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="0.333333" ixy="0" ixz="0" iyy="0.483333" iyz="0" izz="0.683333"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.5 0.4 0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.5 0.4 0.2"/></geometry>
    </collision>
  </link>

  <joint name="arm_yaw_joint" type="revolute">
    <parent link="base"/>
    <child link="arm_column"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="2.0"/>
    <dynamics damping="0.3" friction="0.1"/>
  </joint>

  <link name="arm_column">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00846667" ixy="0" ixz="0" iyy="0.00846667" iyz="0" izz="0.0036"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
  </link>

  <joint name="arm_shoulder_joint" type="revolute">
    <parent link="arm_column"/>
    <child link="arm_upper"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="60" velocity="2.0"/>
    <dynamics damping="0.3" friction="0.1"/>
  </joint>

  <link name="arm_upper">
    <inertial>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0159125" ixy="0" ixz="0" iyy="0.0159125" iyz="0" izz="0.0012"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.35"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.35"/></geometry>
    </collision>
  </link>

  <joint name="arm_elbow_joint" type="revolute">
    <parent link="arm_upper"/>
    <child link="arm_fore"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="30" velocity="2.5"/>
    <dynamics damping="0.2" friction="0.05"/>
  </joint>

  <link name="arm_fore">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00780625" ixy="0" ixz="0" iyy="0.00780625" iyz="0" izz="0.0006125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.3"/></geometry>
    </collision>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="arm_fore"/>
    <child link="tool"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
  </joint>

  <link name="tool"/>
</robot>
