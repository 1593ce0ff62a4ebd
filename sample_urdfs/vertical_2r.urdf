<?xml version="1.0"?>
<!--
  vertical_2r.urdf : a 2R arm moving in the vertical x-z plane, for closed-form statics.

  Both joint axes are along -y, so a positive angle raises the arm; gravity is -z.
    l1 = 1.0 m  (joint1 -> joint2, along link1 x), link1 2.0 kg, COM at 0.5 m
    l2 = 0.5 m  (joint2 -> tip,    along link2 x), link2 1.0 kg, COM at 0.25 m
  Tip position: (l1 c1 + l2 c12, 0, l1 s1 + l2 s12). Effort limits 60 and 20 N m.
  Gravity torques (g = 9.81): tau2 = g m2 (l2/2) c12, tau1 = g (m1 l1/2 c1 + m2 (l1 c1 + l2/2 c12)).
  The tip is a massless marker frame (no inertial). Inertias are solid rods matching the
  collision cylinders.
-->
<robot name="vertical_2r">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000866667" ixy="0" ixz="0" iyy="0.000866667" iyz="0" izz="0.0009"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </visual>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="60" velocity="3.0"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.5 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0016" ixy="0" ixz="0" iyy="0.167467" iyz="0" izz="0.167467"/>
    </inertial>
    <visual>
      <origin xyz="0.5 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.04" length="1.0"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.5 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.04" length="1.0"/></geometry>
    </collision>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="1.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="20" velocity="3.0"/>
    <dynamics damping="0.05" friction="0.0"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00045" ixy="0" ixz="0" iyy="0.0210583" iyz="0" izz="0.0210583"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 1.57079633 0"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry>
    </collision>
  </link>

  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>

  <link name="tip"/>
</robot>
