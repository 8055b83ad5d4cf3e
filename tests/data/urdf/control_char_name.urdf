<?xml version="1.0"?>
<!-- broken on purpose for the loader tests (kicklab): the base link's name holds a carriage
     return (fuzz_urdf found that the outline and urdfdom then disagree on the name, and the
     loader dereferenced a null link). Made from two_link.urdf. -->
<robot name="two_link" xmlns:kicklab="https://kicklab.invalid/urdf-extensions">
  <material name="red"><color rgba="1 0 0 1"/></material>
  <link name="base">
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
    <collision name="base_box">
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.1 0.2 0.3"/></geometry>
    </collision>
  </link>
  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="1.0" effort="3" velocity="4"/>
  </joint>
  <link name="arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/>
    </inertial>
    <visual>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/tetra.obj" scale="1 1 1"/></geometry>
    </visual>
    <collision name="arm_capsule">
      <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.02" length="0.2"/></geometry>
      <kicklab:capsule radius="0.02" length="0.2"/>
    </collision>
    <collision name="arm_tip">
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.05"/></geometry>
    </collision>
  </link>
</robot>
