<?xml version="1.0"?>
<robot name="bad">
  <link name="world"/>
  <link name="slab">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="table" type="planar">
    <parent link="world"/>
    <child link="slab"/>
    <axis xyz="0 0 0"/>
  </joint>
</robot>
