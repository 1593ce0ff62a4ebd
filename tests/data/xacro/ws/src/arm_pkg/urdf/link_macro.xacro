<?xml version="1.0"?>
<!-- Macro-only file: meant to be included, expands to no robot links. -->
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="arm_link" params="name length">
    <link name="${name}">
      <inertial>
        <mass value="1.0"/>
        <origin xyz="0 0 ${length / 2}"/>
        <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/>
      </inertial>
      <visual>
        <geometry>
          <mesh filename="package://arm_pkg/meshes/link.stl" scale="1 1 ${length}"/>
        </geometry>
      </visual>
    </link>
  </xacro:macro>
</robot>
