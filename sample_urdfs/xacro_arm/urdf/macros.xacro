<?xml version="1.0"?>
<!--
  macros.xacro : helper macros for jacob_sample_arm (included by arm.urdf.xacro
  through $(find jacob_sample_arm)).
  cylinder_inertial : solid-cylinder inertia along the local z axis, COM at length/2.
  arm_segment       : one revolute joint plus the cylinder link it drives; the link
                      visual uses the shipped mesh meshes/segment.stl (a unit cube
                      centred on the origin, scaled to the segment size).
-->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">

  <xacro:macro name="cylinder_inertial" params="mass radius length">
    <inertial>
      <origin xyz="0 0 ${length / 2}" rpy="0 0 0"/>
      <mass value="${mass}"/>
      <inertia ixx="${mass * (3 * radius * radius + length * length) / 12}" ixy="0" ixz="0"
               iyy="${mass * (3 * radius * radius + length * length) / 12}" iyz="0"
               izz="${mass * radius * radius / 2}"/>
    </inertial>
  </xacro:macro>

  <xacro:macro name="arm_segment"
               params="prefix name parent offset axis length radius mass effort lower:=-2.8 upper:=2.8 velocity:=2.0 rpy:='0 0 0'">
    <joint name="${prefix}${name}_joint" type="revolute">
      <parent link="${prefix}${parent}"/>
      <child link="${prefix}${name}"/>
      <origin xyz="0 0 ${offset}" rpy="${rpy}"/>
      <axis xyz="${axis}"/>
      <limit lower="${lower}" upper="${upper}" effort="${effort}" velocity="${velocity}"/>
      <dynamics damping="0.2" friction="0.05"/>
    </joint>
    <link name="${prefix}${name}">
      <xacro:cylinder_inertial mass="${mass}" radius="${radius}" length="${length}"/>
      <visual>
        <origin xyz="0 0 ${length / 2}" rpy="0 0 0"/>
        <geometry>
          <mesh filename="package://jacob_sample_arm/meshes/segment.stl"
                scale="${2 * radius} ${2 * radius} ${length}"/>
        </geometry>
      </visual>
      <collision>
        <origin xyz="0 0 ${length / 2}" rpy="0 0 0"/>
        <geometry>
          <cylinder radius="${radius}" length="${length}"/>
        </geometry>
      </collision>
    </link>
  </xacro:macro>

</robot>
