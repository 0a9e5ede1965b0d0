<?xml version="1.0"?>
<!-- Flexible two-link arm (the embedded default scene).
     Two aluminium beams (E = 70 GPa, rho = 2700 kg/m^3, nu = 0.33) with a
     0.02 m (y, in-plane) x 0.01 m (z) rectangular section: the upper arm
     0.5 m, the forearm 0.4 m with a 0.2 kg tip mass. The shoulder (at the
     world origin) and the elbow (at the end of the upper arm) are revolute
     about z; the arm moves in the x-y plane and sags under gravity -z. -->
<robot name="two_link_arm">
  <material name="aluminium">
    <color rgba="0.75 0.75 0.8 1"/>
  </material>

  <link name="world"/>

  <link name="upper_arm">
    <!-- matches the beam: m = rho A L = 0.27 kg, centre at 0.25 m -->
    <inertial>
      <origin xyz="0.25 0 0"/>
      <mass value="0.27"/>
      <inertia ixx="1.125e-05" ixy="0" ixz="0" iyy="0.00562725" iyz="0" izz="0.005634"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0"/>
      <geometry>
        <box size="0.5 0.02 0.01"/>
      </geometry>
      <material name="aluminium"/>
    </visual>
  </link>

  <link name="forearm">
    <!-- beam 0.216 kg + tip 0.2 kg; centre of mass at 0.2962 m -->
    <inertial>
      <origin xyz="0.29615 0 0"/>
      <mass value="0.416"/>
      <inertia ixx="9e-06" ixy="0" ixz="0" iyy="0.00703" iyz="0" izz="0.00703"/>
    </inertial>
    <visual>
      <origin xyz="0.2 0 0"/>
      <geometry>
        <box size="0.4 0.02 0.01"/>
      </geometry>
      <material name="aluminium"/>
    </visual>
    <visual>
      <origin xyz="0.4 0 0"/>
      <geometry>
        <sphere radius="0.02"/>
      </geometry>
      <material name="aluminium"/>
    </visual>
  </link>

  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="upper_arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="20" velocity="20"/>
  </joint>

  <joint name="elbow" type="revolute">
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="20" velocity="20"/>
  </joint>

  <flexible link="upper_arm">
    <beam axis="x" length="0.5" elements="10">
      <material youngs_modulus="7e10" density="2700" poisson_ratio="0.33"/>
      <section shape="rectangle" width="0.02" height="0.01"/>
    </beam>
    <modes count="4" reference="clamped" damping_ratio="0.01"/>
  </flexible>

  <flexible link="forearm">
    <beam axis="x" length="0.4" elements="8">
      <material youngs_modulus="7e10" density="2700" poisson_ratio="0.33"/>
      <section shape="rectangle" width="0.02" height="0.01"/>
    </beam>
    <point_mass position="0.4" mass="0.2"/>
    <modes count="4" reference="clamped" damping_ratio="0.01"/>
  </flexible>
</robot>
