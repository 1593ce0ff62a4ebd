<?xml version="1.0"?>
<!--
  hand_mimic_chain.urdf : the shape of the Inspire-style hands on Unitree G1/H1 (no upstream copy
  in the corpus): each finger is driven by one joint; the thumb's distal joint mimics its
  intermediate joint, which mimics its pitch joint (a mimic of a mimic: Pinocchio 4.1 refuses it).
    L_thumb_intermediate_joint = 1.6 * L_thumb_proximal_pitch_joint + 0
    L_thumb_distal_joint       = 2.4 * L_thumb_intermediate_joint + 0.05
                               = 3.84 * L_thumb_proximal_pitch_joint + 0.05
    L_index_intermediate_joint = 1.0 * L_index_proximal_joint + 0
  Independent joints: L_thumb_proximal_yaw_joint, L_thumb_proximal_pitch_joint, L_index_proximal_joint.
  Tips: L_thumb_tip, L_index_tip (fixed frames at the distal ends).
-->
<robot name="hand_mimic_chain">
  <link name="L_hand_base_link">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.3"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_thumb_proximal_base">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_thumb_proximal">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_thumb_intermediate">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_thumb_distal">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_index_proximal">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_index_intermediate">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.02"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_thumb_tip">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.001"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <link name="L_index_tip">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.001"/><inertia ixx="2e-6" ixy="0" ixz="0" iyy="2e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <joint name="L_thumb_proximal_yaw_joint" type="revolute">
    <parent link="L_hand_base_link"/>
    <child link="L_thumb_proximal_base"/>
    <origin xyz="-0.01 0.02 0.07" rpy="1.5708 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.1" upper="1.3" effort="1" velocity="3"/>
  </joint>
  <joint name="L_thumb_proximal_pitch_joint" type="revolute">
    <parent link="L_thumb_proximal_base"/>
    <child link="L_thumb_proximal"/>
    <origin xyz="0.005 0.015 0" rpy="0 0 -0.3"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="1" velocity="3"/>
  </joint>
  <joint name="L_thumb_intermediate_joint" type="revolute">
    <parent link="L_thumb_proximal"/>
    <child link="L_thumb_intermediate"/>
    <origin xyz="0.045 0.012 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.8" effort="1" velocity="3"/>
    <mimic joint="L_thumb_proximal_pitch_joint" multiplier="1.6" offset="0"/>
  </joint>
  <joint name="L_thumb_distal_joint" type="revolute">
    <parent link="L_thumb_intermediate"/>
    <child link="L_thumb_distal"/>
    <origin xyz="0.022 -0.004 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.2" effort="1" velocity="3"/>
    <mimic joint="L_thumb_intermediate_joint" multiplier="2.4" offset="0.05"/>
  </joint>
  <joint name="L_index_proximal_joint" type="revolute">
    <parent link="L_hand_base_link"/>
    <child link="L_index_proximal"/>
    <origin xyz="0.0003 0.03 0.14" rpy="0 -0.05 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.7" effort="1" velocity="3"/>
  </joint>
  <joint name="L_index_intermediate_joint" type="revolute">
    <parent link="L_index_proximal"/>
    <child link="L_index_intermediate"/>
    <origin xyz="0 -0.003 0.032" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.7" effort="1" velocity="3"/>
    <mimic joint="L_index_proximal_joint" multiplier="1.0" offset="0"/>
  </joint>
  <joint name="L_thumb_tip_joint" type="fixed">
    <parent link="L_thumb_distal"/>
    <child link="L_thumb_tip"/>
    <origin xyz="0.03 0.01 0" rpy="0 0 0"/>
  </joint>
  <joint name="L_index_tip_joint" type="fixed">
    <parent link="L_index_intermediate"/>
    <child link="L_index_tip"/>
    <origin xyz="0 -0.01 0.045" rpy="0 0 0"/>
  </joint>
</robot>
