<?xml version="1.0"?>
<!-- A free flexible beam in 3-D (tests/suite/free_body_3d.rs): 1 m long,
     0.3 m x 0.1 m rectangular section, soft (E = 5e7 Pa, rho = 2700 kg/m^3,
     nu = 0.3; first free-free bending mode near 14 Hz), on a floating
     joint from the world, 6 free-free modes (mean-axis frame). -->
<robot name="free_beam_3d">
  <link name="world"/>
  <link name="beam"/>
  <joint name="free" type="floating">
    <parent link="world"/>
    <child link="beam"/>
  </joint>
  <flexible link="beam">
    <beam axis="x" length="1.0" elements="12">
      <material youngs_modulus="5e7" density="2700" poisson_ratio="0.3"/>
      <section shape="rectangle" width="0.3" height="0.1"/>
    </beam>
    <modes count="6" reference="free"/>
  </flexible>
</robot>
