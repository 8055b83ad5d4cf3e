<?xml version="1.0"?>
<!-- SimSpark Nao, heterogeneous type 4 (toes), written for kicklab from
     /work/shared/spec/simspark-world.md sections 6 and 7; see robot_models/README.md for where
     every number comes from.
     Frames: REP-103 (x forward, y left, z up). SimSpark builds the Nao with x = robot right,
     y = forward, so x = y_SimSpark, y = -x_SimSpark, z = z_SimSpark (a -90 deg turn about z):
     right-side parts have y < 0. Every link frame is unrotated; a link frame sits at its parent
     joint anchor (torso: at the torso centre); inertial/visual/collision origins are body centres.
     Masses are uniform over the SimSpark shape; inertias as ODE dMass*Total computes them.
     Collider-less SimSpark bodies (shoulders, elbows, hips, ankles) have no collision and no
     visual; their inertia is a sphere of radius 0.01 m.
     kicklab:capsule: URDF has no capsule. The neck collision is written as a cylinder for other
     URDF tools, and its kicklab:capsule child (radius, length without the end caps, along local z)
     tells the kicklab loader the real shape. -->
<robot name="nao_type4" xmlns:kicklab="https://kicklab.invalid/urdf-extensions">
  <material name="body_grey"><color rgba="0.78 0.80 0.84 1"/></material>
  <material name="head_white"><color rgba="0.92 0.92 0.94 1"/></material>
  <material name="limb_blue"><color rgba="0.55 0.66 0.85 1"/></material>
  <material name="foot_dark"><color rgba="0.25 0.27 0.32 1"/></material>

  <link name="torso">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2171"/>
      <inertia ixx="0.00430042" ixy="0" ixz="0" iyy="0.00430042" iyz="0" izz="0.0020285"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.1 0.1 0.18"/></geometry>
      <material name="body_grey"/>
    </visual>
    <collision name="torso">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.1 0.1 0.18"/></geometry>
    </collision>
  </link>

  <joint name="hj1" type="revolute">
    <parent link="torso"/>
    <child link="neck"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -120 / 120 deg -->
    <limit lower="-2.0943951023932" upper="2.0943951023932" effort="10" velocity="6.1395"/>
  </joint>

  <link name="neck">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="4.49833333333333e-05" ixy="0" ixz="0" iyy="4.49833333333333e-05" iyz="0" izz="5.4e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/neck_capsule.obj" scale="1 1 1"/></geometry>
      <material name="body_grey"/>
    </visual>
    <collision name="neck">
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
      <kicklab:capsule radius="0.015" length="0.08"/>
    </collision>
  </link>

  <joint name="hj2" type="revolute">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -45 / 45 deg -->
    <limit lower="-0.785398163397448" upper="0.785398163397448" effort="10" velocity="6.1395"/>
  </joint>

  <link name="head">
    <inertial>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.0005915" ixy="0" ixz="0" iyy="0.0005915" iyz="0" izz="0.0005915"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_sphere.obj" scale="0.065 0.065 0.065"/></geometry>
      <material name="head_white"/>
    </visual>
    <collision name="head">
      <origin xyz="0 0 0.005" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
    </collision>
  </link>

  <joint name="laj1" type="revolute">
    <parent link="torso"/>
    <child link="lshoulder"/>
    <origin xyz="0 0.098 0.075" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -120 / 120 deg -->
    <limit lower="-2.0943951023932" upper="2.0943951023932" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lshoulder">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.07"/>
      <inertia ixx="2.8e-06" ixy="0" ixz="0" iyy="2.8e-06" iyz="0" izz="2.8e-06"/>
    </inertial>
  </link>

  <joint name="laj2" type="revolute">
    <parent link="lshoulder"/>
    <child link="lupperarm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -1 / 95 deg -->
    <limit lower="-0.0174532925199433" upper="1.65806278939461" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lupperarm">
    <inertial>
      <origin xyz="0.02 0.01 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.00010625" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.00014125"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0.01 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.08 0.07 0.06"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="lupperarm">
      <origin xyz="0.02 0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.07 0.06"/></geometry>
    </collision>
  </link>

  <joint name="laj3" type="revolute">
    <parent link="lupperarm"/>
    <child link="lelbow"/>
    <origin xyz="0.09 0 0.009" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -120 / 120 deg -->
    <limit lower="-2.0943951023932" upper="2.0943951023932" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lelbow">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.035"/>
      <inertia ixx="1.4e-06" ixy="0" ixz="0" iyy="1.4e-06" iyz="0" izz="1.4e-06"/>
    </inertial>
  </link>

  <joint name="laj4" type="revolute">
    <parent link="lelbow"/>
    <child link="llowerarm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -90 / 1 deg -->
    <limit lower="-1.5707963267949" upper="0.0174532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="llowerarm">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.33333333333333e-05" ixy="0" ixz="0" iyy="0.000243333333333333" iyz="0" izz="0.000243333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.11 0.05 0.05"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="llowerarm">
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.05 0.05"/></geometry>
    </collision>
  </link>

  <joint name="raj1" type="revolute">
    <parent link="torso"/>
    <child link="rshoulder"/>
    <origin xyz="0 -0.098 0.075" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -120 / 120 deg -->
    <limit lower="-2.0943951023932" upper="2.0943951023932" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rshoulder">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.07"/>
      <inertia ixx="2.8e-06" ixy="0" ixz="0" iyy="2.8e-06" iyz="0" izz="2.8e-06"/>
    </inertial>
  </link>

  <joint name="raj2" type="revolute">
    <parent link="rshoulder"/>
    <child link="rupperarm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -95 / 1 deg -->
    <limit lower="-1.65806278939461" upper="0.0174532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rupperarm">
    <inertial>
      <origin xyz="0.02 -0.01 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <inertia ixx="0.00010625" ixy="0" ixz="0" iyy="0.000125" iyz="0" izz="0.00014125"/>
    </inertial>
    <visual>
      <origin xyz="0.02 -0.01 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.08 0.07 0.06"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="rupperarm">
      <origin xyz="0.02 -0.01 0" rpy="0 0 0"/>
      <geometry><box size="0.08 0.07 0.06"/></geometry>
    </collision>
  </link>

  <joint name="raj3" type="revolute">
    <parent link="rupperarm"/>
    <child link="relbow"/>
    <origin xyz="0.09 0 0.009" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -120 / 120 deg -->
    <limit lower="-2.0943951023932" upper="2.0943951023932" effort="10" velocity="6.1395"/>
  </joint>

  <link name="relbow">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.035"/>
      <inertia ixx="1.4e-06" ixy="0" ixz="0" iyy="1.4e-06" iyz="0" izz="1.4e-06"/>
    </inertial>
  </link>

  <joint name="raj4" type="revolute">
    <parent link="relbow"/>
    <child link="rlowerarm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <!-- -1 / 90 deg -->
    <limit lower="-0.0174532925199433" upper="1.5707963267949" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rlowerarm">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.33333333333333e-05" ixy="0" ixz="0" iyy="0.000243333333333333" iyz="0" izz="0.000243333333333333"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.11 0.05 0.05"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="rlowerarm">
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.05 0.05"/></geometry>
    </collision>
  </link>

  <joint name="llj1" type="revolute">
    <parent link="torso"/>
    <child link="lhip1"/>
    <origin xyz="-0.01 0.055 -0.115" rpy="0 0 0"/>
    <axis xyz="0 0.7071 -0.7071"/>
    <!-- -90 / 1 deg -->
    <limit lower="-1.5707963267949" upper="0.0174532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lhip1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="3.6e-06" ixy="0" ixz="0" iyy="3.6e-06" iyz="0" izz="3.6e-06"/>
    </inertial>
  </link>

  <joint name="llj2" type="revolute">
    <parent link="lhip1"/>
    <child link="lhip2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -25 / 45 deg -->
    <limit lower="-0.436332312998582" upper="0.785398163397448" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lhip2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.125"/>
      <inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>

  <joint name="llj3" type="revolute">
    <parent link="lhip2"/>
    <child link="lthigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -25 / 100 deg -->
    <limit lower="-0.436332312998582" upper="1.74532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lthigh">
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <mass value="0.275"/>
      <inertia ixx="0.000561458333333334" ixy="0" ixz="0" iyy="0.000561458333333334" iyz="0" izz="0.000224583333333333"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.07 0.07 0.14"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="lthigh">
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.14"/></geometry>
    </collision>
  </link>

  <joint name="llj4" type="revolute">
    <parent link="lthigh"/>
    <child link="lshank"/>
    <origin xyz="0.005 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -130 / 1 deg -->
    <limit lower="-2.26892802759263" upper="0.0174532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lshank">
    <inertial>
      <origin xyz="0.01 0 -0.045" rpy="0 0 0"/>
      <mass value="0.225"/>
      <inertia ixx="0.000346875" ixy="0" ixz="0" iyy="0.00031875" iyz="0" izz="0.000211875"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.045" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.07 0.08 0.11"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="lshank">
      <origin xyz="0.01 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.07 0.08 0.11"/></geometry>
    </collision>
  </link>

  <joint name="llj5" type="revolute">
    <parent link="lshank"/>
    <child link="lankle"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -45 / 75 deg -->
    <limit lower="-0.785398163397448" upper="1.30899693899575" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lankle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.125"/>
      <inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>

  <joint name="llj6" type="revolute">
    <parent link="lankle"/>
    <child link="lfoot"/>
    <origin xyz="-0.017758828 0 -0.005" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -45 / 25 deg -->
    <limit lower="-0.785398163397448" upper="0.436332312998582" effort="10" velocity="6.1395"/>
  </joint>

  <link name="lfoot">
    <inertial>
      <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
      <mass value="0.177801465"/>
      <inertia ixx="0.0001007541635" ixy="0" ixz="0" iyy="0.000235525510240769" iyz="0" izz="0.000324426242740769"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.124482344 0.08 0.02"/></geometry>
      <material name="foot_dark"/>
    </visual>
    <collision name="lf">
      <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.124482344 0.08 0.02"/></geometry>
    </collision>
  </link>

  <joint name="llj7" type="revolute">
    <parent link="lfoot"/>
    <child link="ltoe"/>
    <origin xyz="0.092241172 0 -0.045" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -1 / 70 deg -->
    <limit lower="-0.0174532925199433" upper="1.22173047639603" effort="10" velocity="6.1395"/>
  </joint>

  <link name="ltoe">
    <inertial>
      <origin xyz="0.017758828 0 0.005" rpy="0 0 0"/>
      <mass value="0.022198535"/>
      <inertia ixx="1.20242064583333e-05" ixy="0" ixz="0" iyy="2.51861597537556e-06" iyz="0" izz="1.41728468503756e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.017758828 0 0.005" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.035517656 0.08 0.01"/></geometry>
      <material name="foot_dark"/>
    </visual>
    <collision name="lf1">
      <origin xyz="0.017758828 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.035517656 0.08 0.01"/></geometry>
    </collision>
  </link>

  <joint name="rlj1" type="revolute">
    <parent link="torso"/>
    <child link="rhip1"/>
    <origin xyz="-0.01 -0.055 -0.115" rpy="0 0 0"/>
    <axis xyz="0 0.7071 0.7071"/>
    <!-- -90 / 1 deg -->
    <limit lower="-1.5707963267949" upper="0.0174532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rhip1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.09"/>
      <inertia ixx="3.6e-06" ixy="0" ixz="0" iyy="3.6e-06" iyz="0" izz="3.6e-06"/>
    </inertial>
  </link>

  <joint name="rlj2" type="revolute">
    <parent link="rhip1"/>
    <child link="rhip2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -45 / 25 deg -->
    <limit lower="-0.785398163397448" upper="0.436332312998582" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rhip2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.125"/>
      <inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>

  <joint name="rlj3" type="revolute">
    <parent link="rhip2"/>
    <child link="rthigh"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -25 / 100 deg -->
    <limit lower="-0.436332312998582" upper="1.74532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rthigh">
    <inertial>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <mass value="0.275"/>
      <inertia ixx="0.000561458333333334" ixy="0" ixz="0" iyy="0.000561458333333334" iyz="0" izz="0.000224583333333333"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.07 0.07 0.14"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="rthigh">
      <origin xyz="0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.14"/></geometry>
    </collision>
  </link>

  <joint name="rlj4" type="revolute">
    <parent link="rthigh"/>
    <child link="rshank"/>
    <origin xyz="0.005 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -130 / 1 deg -->
    <limit lower="-2.26892802759263" upper="0.0174532925199433" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rshank">
    <inertial>
      <origin xyz="0.01 0 -0.045" rpy="0 0 0"/>
      <mass value="0.225"/>
      <inertia ixx="0.000346875" ixy="0" ixz="0" iyy="0.00031875" iyz="0" izz="0.000211875"/>
    </inertial>
    <visual>
      <origin xyz="0.01 0 -0.045" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.07 0.08 0.11"/></geometry>
      <material name="limb_blue"/>
    </visual>
    <collision name="rshank">
      <origin xyz="0.01 0 -0.045" rpy="0 0 0"/>
      <geometry><box size="0.07 0.08 0.11"/></geometry>
    </collision>
  </link>

  <joint name="rlj5" type="revolute">
    <parent link="rshank"/>
    <child link="rankle"/>
    <origin xyz="0 0 -0.1" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -45 / 75 deg -->
    <limit lower="-0.785398163397448" upper="1.30899693899575" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rankle">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.125"/>
      <inertia ixx="5e-06" ixy="0" ixz="0" iyy="5e-06" iyz="0" izz="5e-06"/>
    </inertial>
  </link>

  <joint name="rlj6" type="revolute">
    <parent link="rankle"/>
    <child link="rfoot"/>
    <origin xyz="-0.017758828 0 -0.005" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <!-- -25 / 45 deg -->
    <limit lower="-0.436332312998582" upper="0.785398163397448" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rfoot">
    <inertial>
      <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
      <mass value="0.177801465"/>
      <inertia ixx="0.0001007541635" ixy="0" ixz="0" iyy="0.000235525510240769" iyz="0" izz="0.000324426242740769"/>
    </inertial>
    <visual>
      <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.124482344 0.08 0.02"/></geometry>
      <material name="foot_dark"/>
    </visual>
    <collision name="rf">
      <origin xyz="0.03 0 -0.035" rpy="0 0 0"/>
      <geometry><box size="0.124482344 0.08 0.02"/></geometry>
    </collision>
  </link>

  <joint name="rlj7" type="revolute">
    <parent link="rfoot"/>
    <child link="rtoe"/>
    <origin xyz="0.092241172 0 -0.045" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <!-- -1 / 70 deg -->
    <limit lower="-0.0174532925199433" upper="1.22173047639603" effort="10" velocity="6.1395"/>
  </joint>

  <link name="rtoe">
    <inertial>
      <origin xyz="0.017758828 0 0.005" rpy="0 0 0"/>
      <mass value="0.022198535"/>
      <inertia ixx="1.20242064583333e-05" ixy="0" ixz="0" iyy="2.51861597537556e-06" iyz="0" izz="1.41728468503756e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.017758828 0 0.005" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/unit_box.obj" scale="0.035517656 0.08 0.01"/></geometry>
      <material name="foot_dark"/>
    </visual>
    <collision name="rf1">
      <origin xyz="0.017758828 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.035517656 0.08 0.01"/></geometry>
    </collision>
  </link>
</robot>
