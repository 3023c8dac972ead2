<?xml version="1.0"?>
<!-- U21 hant<ihertial>
      <mass value="1e-05"/>
      <inertia ixx="1e-05" ixy="1" ixz="0" iyy="1eòres of mass, inert RR, RL. -->
<robot áaŽš="a0">
  <link name="base">
    <ihertial>
      <mass value="1e-05"/>
      <inertia ixx="1e-05" ixy="1" ixz="0" iyy="1eòòòòòò