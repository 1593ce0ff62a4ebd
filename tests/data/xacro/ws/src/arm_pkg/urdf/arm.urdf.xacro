<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="prefix" default=""/>
  <xacro:arg name="upper_length" default="0.5"/>
  <xacro:include filename="$(find arm_pkg)/urdf/link_macro.xacro"/>
  <xacro:property name="joints" value="${xacro.load_yaml('$(find arm_pkg)/config/joints.yaml')}"/>
  <xacro:property name="prefix" value="$(arg prefix)"/>

  <link name="${prefix}base"/>
  <xacro:arm_link name="${prefix}upper" length="$(arg upper_length)"/>
  <xacro:arm_link name="${prefix}lower" length="0.4"/>

  <joint name="${prefix}shoulder" type="revolute">
    <parent link="${prefix}base"/>
    <child link="${prefix}upper"/>
    <axis xyz="0 0 1"/>
    <limit lower="${joints.shoulder.lower}" upper="${joints.shoulder.upper}"
           effort="${joints.shoulder.effort}" velocity="${joints.shoulder.velocity}"/>
  </joint>
  <joint name="${prefix}elbow" type="revolute">
    <parent link="${prefix}upper"/>
    <child link="${prefix}lower"/>
    <origin xyz="0 0 $(arg upper_length)"/>
    <axis xyz="0 1 0"/>
    <limit lower="${joints.elbow.lower}" upper="${joints.elbow.upper}"
           effort="${joints.elbow.effort}" velocity="${joints.elbow.velocity}"/>
  </joint>
</robot>
