<?xml version="1.0"?>
<!-- A 12 kg quadruped with collision meshes found through a package search path: a
     rounded-box trunk (OBJ) whose hull encloses the thighs' upper ends, capsule thighs
     (STL) and shanks (DAE, in millimetres). One visual mesh does not exist.
     Written by make_test_robots.py. -->
<robot name="mesh_quadruped">
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="6"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.085" iyz="0" izz="0.1"/>
    </inertial>
    <visual><geometry><mesh filename="package://anyleg_meshes/meshes/trunk.obj"/></geometry></visual>
    <visual><geometry><mesh filename="package://anyleg_meshes/meshes/trunk_decals.obj"/></geometry></visual>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/trunk.obj"/></geometry></collision>
  </link>
  <joint name="lf_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="lf_hip"/>
    <origin xyz="0.16 0.12 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="lf_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000166667" ixy="0" ixz="0" iyy="0.000166667" iyz="0" izz="0.000166667"/>
    </inertial>
  </link>
  <joint name="lf_hip_pitch" type="revolute">
    <parent link="lf_hip"/>
    <child link="lf_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="40" velocity="20"/>
  </joint>
  <link name="lf_thigh">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.8"/>
      <inertia ixx="0.00279167" ixy="0" ixz="0" iyy="0.00279167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/thigh.stl"/></geometry></collision>
  </link>
  <joint name="lf_knee" type="revolute">
    <parent link="lf_thigh"/>
    <child link="lf_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 -0.8 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="40" velocity="20"/>
  </joint>
  <link name="lf_shank">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.00103" ixy="0" ixz="0" iyy="0.00103" iyz="0" izz="6e-05"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/shank.dae"/></geometry></collision>
  </link>
  <joint name="lf_foot_fixed" type="fixed">
    <parent link="lf_shank"/>
    <child link="lf_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0.4 0"/>
  </joint>
  <link name="lf_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.25e-05" ixy="0" ixz="0" iyy="1.25e-05" iyz="0" izz="1.25e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="rf_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="rf_hip"/>
    <origin xyz="0.16 -0.12 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="rf_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000166667" ixy="0" ixz="0" iyy="0.000166667" iyz="0" izz="0.000166667"/>
    </inertial>
  </link>
  <joint name="rf_hip_pitch" type="revolute">
    <parent link="rf_hip"/>
    <child link="rf_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="40" velocity="20"/>
  </joint>
  <link name="rf_thigh">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.8"/>
      <inertia ixx="0.00279167" ixy="0" ixz="0" iyy="0.00279167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/thigh.stl"/></geometry></collision>
  </link>
  <joint name="rf_knee" type="revolute">
    <parent link="rf_thigh"/>
    <child link="rf_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 -0.8 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="40" velocity="20"/>
  </joint>
  <link name="rf_shank">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.00103" ixy="0" ixz="0" iyy="0.00103" iyz="0" izz="6e-05"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/shank.dae"/></geometry></collision>
  </link>
  <joint name="rf_foot_fixed" type="fixed">
    <parent link="rf_shank"/>
    <child link="rf_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0.4 0"/>
  </joint>
  <link name="rf_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.25e-05" ixy="0" ixz="0" iyy="1.25e-05" iyz="0" izz="1.25e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="lh_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="lh_hip"/>
    <origin xyz="-0.16 0.12 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="lh_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000166667" ixy="0" ixz="0" iyy="0.000166667" iyz="0" izz="0.000166667"/>
    </inertial>
  </link>
  <joint name="lh_hip_pitch" type="revolute">
    <parent link="lh_hip"/>
    <child link="lh_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="40" velocity="20"/>
  </joint>
  <link name="lh_thigh">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.8"/>
      <inertia ixx="0.00279167" ixy="0" ixz="0" iyy="0.00279167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/thigh.stl"/></geometry></collision>
  </link>
  <joint name="lh_knee" type="revolute">
    <parent link="lh_thigh"/>
    <child link="lh_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 -0.8 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="40" velocity="20"/>
  </joint>
  <link name="lh_shank">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.00103" ixy="0" ixz="0" iyy="0.00103" iyz="0" izz="6e-05"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/shank.dae"/></geometry></collision>
  </link>
  <joint name="lh_foot_fixed" type="fixed">
    <parent link="lh_shank"/>
    <child link="lh_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0.4 0"/>
  </joint>
  <link name="lh_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.25e-05" ixy="0" ixz="0" iyy="1.25e-05" iyz="0" izz="1.25e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="rh_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="rh_hip"/>
    <origin xyz="-0.16 -0.12 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="40" velocity="20"/>
  </joint>
  <link name="rh_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.000166667" ixy="0" ixz="0" iyy="0.000166667" iyz="0" izz="0.000166667"/>
    </inertial>
  </link>
  <joint name="rh_hip_pitch" type="revolute">
    <parent link="rh_hip"/>
    <child link="rh_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.4 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="40" velocity="20"/>
  </joint>
  <link name="rh_thigh">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.8"/>
      <inertia ixx="0.00279167" ixy="0" ixz="0" iyy="0.00279167" iyz="0" izz="0.00025"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/thigh.stl"/></geometry></collision>
  </link>
  <joint name="rh_knee" type="revolute">
    <parent link="rh_thigh"/>
    <child link="rh_shank"/>
    <origin xyz="0 0 -0.2" rpy="0 -0.8 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="40" velocity="20"/>
  </joint>
  <link name="rh_shank">
    <inertial>
      <origin xyz="0 0 -0.1"/>
      <mass value="0.3"/>
      <inertia ixx="0.00103" ixy="0" ixz="0" iyy="0.00103" iyz="0" izz="6e-05"/>
    </inertial>
    <collision><geometry><mesh filename="package://anyleg_meshes/meshes/shank.dae"/></geometry></collision>
  </link>
  <joint name="rh_foot_fixed" type="fixed">
    <parent link="rh_shank"/>
    <child link="rh_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0.4 0"/>
  </joint>
  <link name="rh_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.25e-05" ixy="0" ixz="0" iyy="1.25e-05" iyz="0" izz="1.25e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
</robot>
