<!--
  mjcf_arm.xml : a 4-DoF MJCF arm, the MuJoCo twin of mjcf_arm_twin.urdf (same body/link and
  joint names, same placements), for MJCF input checks.

  joint1 hinge z; joint2 hinge y in a body turned by rpy (0.3, 0, 0); joint3 hinge about the
  unaligned axis (0.6, 0, 0.8); joint4 slide x in [0, 0.1] m; tool: a body without a joint
  (fixed) at (0.1, 0, 0.05), turned by rpy (0, 0.5, 0.2). Quaternions are MuJoCo's w x y z of
  the URDF twin's rpy. Effort limits: joint1 from actuatorfrcrange, joint2 from a motor
  (gear 2 x ctrlrange 15 = 30 N m), joint3 and joint4 from motors' forcerange.
-->
<mujoco model="mjcf_arm">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="base_link">
      <inertial pos="0 0 0.05" mass="2.0" diaginertia="0.005 0.005 0.004"/>
      <body name="link1" pos="0 0 0.1">
        <joint name="joint1" type="hinge" axis="0 0 1" range="-2.8 2.8" actuatorfrcrange="-60 60"/>
        <inertial pos="0 0 0.15" mass="1.8" diaginertia="0.014 0.014 0.002"/>
        <body name="link2" pos="0 0 0.3" quat="0.9887710779360422 0.14943813247359922 0 0">
          <joint name="joint2" type="hinge" axis="0 1 0" range="-2.0 2.0"/>
          <inertial pos="0.12 0 0" mass="1.4" diaginertia="0.001 0.007 0.007"/>
          <body name="link3" pos="0.25 0 0">
            <joint name="joint3" type="hinge" axis="0.6 0 0.8" range="-2.5 2.5"/>
            <inertial pos="0.1 0 0" mass="0.9" diaginertia="0.0005 0.003 0.003"/>
            <body name="link4" pos="0.2 0 0">
              <joint name="joint4" type="slide" axis="1 0 0" range="0 0.1"/>
              <inertial pos="0.05 0 0" mass="0.4" diaginertia="0.0002 0.0004 0.0004"/>
              <body name="tool" pos="0.1 0 0.05" quat="0.9640718953917106 -0.024699182544331687 0.2461679699645253 0.09672983749092606"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="motor2" joint="joint2" gear="2" ctrlrange="-15 15"/>
    <motor name="motor3" joint="joint3" forcerange="-12 12"/>
    <motor name="motor4" joint="joint4" forcerange="-80 80"/>
  </actuator>
</mujoco>
