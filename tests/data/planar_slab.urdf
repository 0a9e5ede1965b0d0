<?xml version="1.0"?>
<!-- A rigid slab on a planar joint (tests/suite/free_body_3d.rs): the plane
     is tilted 0.5 rad about x (normal n = (0, -sin 0.5, cos 0.5)), so
     gravity -z has a component in the plane; the centre of mass is off the
     link origin in the plane and no principal axis lies along n. -->
<robot name="planar_slab">
  <link name="world"/>
  <link name="slab">
    <inertial>
      <origin xyz="0.1 0.05 0"/>
      <mass value="2"/>
      <inertia ixx="0.3" ixy="0.05" ixz="0.04" iyy="0.4" iyz="0.03" izz="0.5"/>
    </inertial>
  </link>
  <joint name="table" type="planar">
    <origin xyz="0 0 0" rpy="0.5 0 0"/>
    <parent link="world"/>
    <child link="slab"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
