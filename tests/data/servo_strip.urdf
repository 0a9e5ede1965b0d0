<?xml version="1.0"?>
<!-- One flexible steel strip on a servoed revolute joint about z
     (tests/python/test_servo_flexible.py). E = 210 GPa, rho = 7850 kg/m^3,
     L = 0.5 m, section 7.5 mm (y, in the x-y plane of motion) x 20 mm (z):
     EI_z = E h b^3 / 12 = 147.66 N m^2, rho A = 1.1775 kg/m, so the
     clamped (Euler-Bernoulli cantilever) bending frequencies in the plane
     are f1 = (1.8751^2 / 2 pi) sqrt(EI / (rho A L^4)) = 25.07 Hz and
     f2 = (4.6941 / 1.8751)^2 f1 = 157.1 Hz; one mode is kept.
     Inertial: m = rho A L = 0.58875 kg, centre at 0.25 m, izz = m L^2/12 +
     m b^2/12; about the joint m L^2 / 3 = 0.0490625 kg m^2 (+ 2.8e-6).
     Limits far above what the servo asks (the test's servo must stay linear). -->
<robot name="servo_strip">
  <link name="world"/>
  <link name="strip">
    <inertial>
      <origin xyz="0.25 0 0"/>
      <mass value="0.58875"/>
      <inertia ixx="2.0348e-05" ixy="0" ixz="0" iyy="0.012285" iyz="0" izz="0.0122683"/>
    </inertial>
    <visual>
      <origin xyz="0.25 0 0"/>
      <geometry><box size="0.5 0.0075 0.02"/></geometry>
    </visual>
  </link>
  <joint name="hub" type="revolute">
    <parent link="world"/>
    <child link="strip"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-10" upper="10" effort="100000" velocity="1000"/>
  </joint>
  <flexible link="strip">
    <beam axis="x" length="0.5" elements="12">
      <material youngs_modulus="2.1e11" density="7850" poisson_ratio="0.3"/>
      <section shape="rectangle" width="0.0075" height="0.02"/>
    </beam>
    <modes count="1" reference="clamped" plane="xy" damping_ratio="0.01"/>
  </flexible>
</robot>
