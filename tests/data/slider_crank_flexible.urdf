<?xml version="1.0"?>
<!-- Simeon's flexible slider-crank (B. Simeon, "Modelling a flexible slider
     crank mechanism by a mixed system of DAEs and PDEs", Math. Modelling of
     Systems 2, 1-18, 1996; the IVP Test Set's `crank` problem), in the x-y
     plane, at dead centre (crank, rod and slider on +x):
       crank   O -> A, rigid, L1 = 0.15 m, M1 = 0.36 kg, J1 = 0.002727 kg m^2
               about O (its motion is prescribed, so only the reaction
               depends on it)
       rod     A -> B, flexible steel beam L2 = 0.30 m, 8 x 8 mm,
               E = 2.0e11 Pa, rho = 7870 kg/m^3 (m = 0.151104 kg), nu = 0.3,
               clamped modes in the x-y plane (the rod frame is the tangent
               frame at the crank pin A)
       slider  B on the x axis, M3 = 0.075552 kg, prismatic along x from
               O, joint value 0 at x = L1 + L2 = 0.45 m
     Tree: world-crank-rod and world-slider; the <loop_joint> closes rod ->
     slider at B. No gravity in the scene (the test set's GRAV = 0). -->
<robot name="slider_crank_flexible">
  <link name="world"/>

  <link name="crank">
    <inertial>
      <origin xyz="0.075 0 0"/>
      <mass value="0.36"/>
      <inertia ixx="1e-5" ixy="0" ixz="0" iyy="7.02e-4" iyz="0" izz="7.02e-4"/>
    </inertial>
  </link>

  <link name="rod"/>

  <link name="slider">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.075552"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>

  <joint name="crank_joint" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="crank"/>
    <axis xyz="0 0 1"/>
  </joint>

  <joint name="rod_joint" type="continuous">
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <parent link="crank"/>
    <child link="rod"/>
    <axis xyz="0 0 1"/>
  </joint>

  <joint name="slider_joint" type="prismatic">
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
    <parent link="world"/>
    <child link="slider"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" effort="0" velocity="100"/>
  </joint>

  <loop_joint name="rod_slider" type="revolute">
    <parent link="rod"/>
    <child link="slider"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <child_origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </loop_joint>

  <flexible link="rod">
    <beam axis="x" length="0.30" elements="24">
      <material youngs_modulus="2.0e11" density="7870" poisson_ratio="0.3"/>
      <section shape="rectangle" width="0.008" height="0.008"/>
    </beam>
    <modes count="6" reference="clamped" plane="xy"/>
  </flexible>
</robot>
