<?xml version="1.0"?>
<!--
  planar_2r.urdf : the textbook planar 2R arm, for closed-form Jacobian checks.

  Motion is in the world x-y plane; both joint axes are along +z.
    l1 = 1.0 m  (joint1 -> joint2, along link1 x)
    l2 = 0.5 m  (joint2 -> tip,    along link2 x)
  Joints: joint1, joint2 (revolute, limits [-pi, pi]); tip_joint (fixed).
  At q = 0 the tip link origin is at (1.5, 0, 0).
  Tip position: (l1 c1 + l2 c12, l1 s1 + l2 s12, 0).
  Links are modelled as solid aluminium-ish rods: link1 2.0 kg (r = 4 cm),
  link2 1.0 kg (r = 3 cm), COMs at mid-length.
-->
<robot name="planar_2r">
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
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159265" upper="3.14159265" effort="50" velocity="3.0"/>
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
    <axis xyz="0 0 1"/>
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

  <link name="tip">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="3.33333e-06" ixy="0" ixz="0" iyy="3.33333e-06" iyz="0" izz="3.33333e-06"/>
    </inertial>
  </link>
</robot>
