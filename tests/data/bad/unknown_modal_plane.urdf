<?xml version="1.0"?>
<robot name="bad">
  <link name="world"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="world"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <flexible link="arm">
    <beam axis="x" length="1" elements="4">
      <material youngs_modulus="2e11" density="7800" poisson_ratio="0.3"/>
      <section shape="rectangle" width="0.02" height="0.02"/>
    </beam>
    <modes count="2" plane="xq"/>
  </flexible>
</robot>
