<?xml version="1.0"?>
<!-- J005 resource-limit, failing sample: elements nested deeper than max_element_depth (64).
     expect: J005 error (no line) -->
<robot name="rule_sample">
  <link name="base_link"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="2.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2"/>
  </joint>
  <link name="upper_arm"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2"/>
  </joint>
  <link name="forearm"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/>
    <child link="hand"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.0" upper="2.0" effort="50" velocity="2"/>
  </joint>
  <link name="hand"><visual><geometry><n0><n1><n2><n3><n4><n5><n6><n7><n8><n9><n10><n11><n12><n13><n14><n15><n16><n17><n18><n19><n20><n21><n22><n23><n24><n25><n26><n27><n28><n29><n30><n31><n32><n33><n34><n35><n36><n37><n38><n39><n40><n41><n42><n43><n44><n45><n46><n47><n48><n49><n50><n51><n52><n53><n54><n55><n56><n57><n58><n59><n60><n61><n62><n63></n63></n62></n61></n60></n59></n58></n57></n56></n55></n54></n53></n52></n51></n50></n49></n48></n47></n46></n45></n44></n43></n42></n41></n40></n39></n38></n37></n36></n35></n34></n33></n32></n31></n30></n29></n28></n27></n26></n25></n24></n23></n22></n21></n20></n19></n18></n17></n16></n15></n14></n13></n12></n11></n10></n9></n8></n7></n6></n5></n4></n3></n2></n1></n0></geometry></visual><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
</robot>
