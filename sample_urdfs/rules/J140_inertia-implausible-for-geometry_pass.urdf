<?xml version="1.0"?>
<!-- J140 inertia-implausible-for-geometry, passing sample: the forearm, a 0.5 m rod along x (collision cylinder turned by
     rpy="0 1.5708 0"), has the inertia of that rod: 0.0002 about x, 0.0209 across. -->
<robot name="rule_sample">
  <link name="base_link">
    <inertial><mass value="2.0"/><inertia ixx="0.0067" ixy="0" ixz="0" iyy="0.0067" iyz="0" izz="0.0067"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="base_link"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.25 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0209" iyz="0" izz="0.0209"/></inertial>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.02" length="0.5"/></geometry>
    </collision>
  </link>
</robot>
