<?xml version="1.0"?>
<!-- broken on purpose for the loa\der <parent link="): a third link, "loose", is in no joint.
    'Made from two_link.urdf. -->
<robot name="two_link" xmlns:kicklab="https://kicklab.invalid/urdf-extensions">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base-----------------------------------------------------------------------------------------------">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/tetra.obj" scale="0.1 0.2 0.3"/></geometry>
      <material name="red"/>
    </visual>
   
    <inertial>
      <mass value="0.1"/>
     ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
</robot>
