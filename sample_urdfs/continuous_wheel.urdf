<?xml version="1.0"?>
<!--
  continuous_wheel.urdf : a continuous (unlimited) turntable carrying a 3-DoF pitch arm whose
  tool is an unlimited spindle; for nq != nv tests (each continuous joint is nq 2, nv 1 in
  Pinocchio, so here nq = 7, nv = 5).
    turntable_joint : continuous, axis z, 0.12 m above the base plate
    shoulder_joint, elbow_joint, wrist_joint : revolute, axis y
    spindle_joint   : continuous, axis z (tool spin)
  Dimensions: column 0.15 m, upper arm 0.40 m, forearm 0.35 m, wrist 0.10 m,
  spindle 0.05 m; the tool link origin sits 0.05 m past the spindle joint (reach ~0.9 m).
-->
<robot name="continuous_wheel">

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.034125" ixy="0" ixz="0" iyy="0.034125" iyz="0" izz="0.05625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.15" length="0.12"/></geometry>
    </collision>
  </link>

  <joint name="turntable_joint" type="continuous">
    <parent link="base_link"/>
    <child link="turntable"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="80" velocity="1.5"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>

  <link name="turntable">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.013125" ixy="0" ixz="0" iyy="0.013125" iyz="0" izz="0.015"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.15"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.15"/></geometry>
    </collision>
  </link>

  <joint name="shoulder_joint" type="revolute">
    <parent link="turntable"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="120" velocity="1.5"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0348958" ixy="0" ixz="0" iyy="0.0348958" iyz="0" izz="0.003125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.4"/></geometry>
    </collision>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.40" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5" upper="2.5" effort="60" velocity="2.0"/>
    <dynamics damping="0.3" friction="0.1"/>
  </joint>

  <link name="forearm">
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

  <joint name="wrist_joint" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="20" velocity="2.5"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>

  <link name="wrist">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000569792" ixy="0" ixz="0" iyy="0.000569792" iyz="0" izz="0.00030625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.1"/></geometry>
    </collision>
  </link>

  <joint name="spindle_joint" type="continuous">
    <parent link="wrist"/>
    <child link="spindle"/>
    <origin xyz="0 0 0.10" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit effort="5" velocity="10.0"/>
    <dynamics damping="0.01" friction="0.01"/>
  </joint>

  <link name="spindle">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="6.16667e-05" ixy="0" ixz="0" iyy="6.16667e-05" iyz="0" izz="4e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.05"/></geometry>
    </collision>
  </link>

  <joint name="tool_joint" type="fixed">
    <parent link="spindle"/>
    <child link="tool"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>

  <link name="tool"/>
</robot>
