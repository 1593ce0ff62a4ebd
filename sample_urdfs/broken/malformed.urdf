<?xml version="1.0"?>
<!--
  broken/malformed.urdf : DEFECT: not well-formed XML. The <link name="link1"> element
  opened on line 21 is closed by a mismatched </joint> tag on line 27, so any XML
  parser fails there ("Opening and ending tag mismatch", reported at line 27).
  Used by lint tests for parse-error reporting with line numbers.
-->
<robot name="malformed">
  <link name="base_link">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0" upper="1.0" effort="10" velocity="1.0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </joint>
</robot>
