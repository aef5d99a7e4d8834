<?xml version="1.0"?>
<!-- A 63 kg quadruped with 0.35 m leg segments, knees bent at the reference pose.
     Written by make_test_robots.py. -->
<robot name="heavy_quadruped">
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="40"/>
      <inertia ixx="0.375" ixy="0" ixz="0" iyy="1.70833" iyz="0" izz="1.93333"/>
    </inertial>
    <collision><geometry><box size="0.7 0.3 0.15"/></geometry></collision>
  </link>
  <joint name="lf_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="lf_hip"/>
    <origin xyz="0.3 0.15 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="300" velocity="15"/>
  </joint>
  <link name="lf_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.000625" iyz="0" izz="0.000625"/>
    </inertial>
  </link>
  <joint name="lf_hip_pitch" type="revolute">
    <parent link="lf_hip"/>
    <child link="lf_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="15"/>
  </joint>
  <link name="lf_thigh">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="3"/>
      <inertia ixx="0.031825" ixy="0" ixz="0" iyy="0.031825" iyz="0" izz="0.0024"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.04" length="0.35"/></geometry></collision>
  </link>
  <joint name="lf_knee" type="revolute">
    <parent link="lf_thigh"/>
    <child link="lf_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 -1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="300" velocity="15"/>
  </joint>
  <link name="lf_shank">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="1"/>
      <inertia ixx="0.0104333" ixy="0" ixz="0" iyy="0.0104333" iyz="0" izz="0.00045"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.03" length="0.35"/></geometry></collision>
  </link>
  <joint name="lf_foot_fixed" type="fixed">
    <parent link="lf_shank"/>
    <child link="lf_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0.5 0"/>
  </joint>
  <link name="lf_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="9.8e-05" ixy="0" ixz="0" iyy="9.8e-05" iyz="0" izz="9.8e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
  <joint name="rf_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="rf_hip"/>
    <origin xyz="0.3 -0.15 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="300" velocity="15"/>
  </joint>
  <link name="rf_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.000625" iyz="0" izz="0.000625"/>
    </inertial>
  </link>
  <joint name="rf_hip_pitch" type="revolute">
    <parent link="rf_hip"/>
    <child link="rf_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="15"/>
  </joint>
  <link name="rf_thigh">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="3"/>
      <inertia ixx="0.031825" ixy="0" ixz="0" iyy="0.031825" iyz="0" izz="0.0024"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.04" length="0.35"/></geometry></collision>
  </link>
  <joint name="rf_knee" type="revolute">
    <parent link="rf_thigh"/>
    <child link="rf_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 -1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="300" velocity="15"/>
  </joint>
  <link name="rf_shank">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="1"/>
      <inertia ixx="0.0104333" ixy="0" ixz="0" iyy="0.0104333" iyz="0" izz="0.00045"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.03" length="0.35"/></geometry></collision>
  </link>
  <joint name="rf_foot_fixed" type="fixed">
    <parent link="rf_shank"/>
    <child link="rf_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0.5 0"/>
  </joint>
  <link name="rf_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="9.8e-05" ixy="0" ixz="0" iyy="9.8e-05" iyz="0" izz="9.8e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
  <joint name="lh_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="lh_hip"/>
    <origin xyz="-0.3 0.15 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="300" velocity="15"/>
  </joint>
  <link name="lh_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.000625" iyz="0" izz="0.000625"/>
    </inertial>
  </link>
  <joint name="lh_hip_pitch" type="revolute">
    <parent link="lh_hip"/>
    <child link="lh_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="15"/>
  </joint>
  <link name="lh_thigh">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="3"/>
      <inertia ixx="0.031825" ixy="0" ixz="0" iyy="0.031825" iyz="0" izz="0.0024"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.04" length="0.35"/></geometry></collision>
  </link>
  <joint name="lh_knee" type="revolute">
    <parent link="lh_thigh"/>
    <child link="lh_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 -1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="300" velocity="15"/>
  </joint>
  <link name="lh_shank">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="1"/>
      <inertia ixx="0.0104333" ixy="0" ixz="0" iyy="0.0104333" iyz="0" izz="0.00045"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.03" length="0.35"/></geometry></collision>
  </link>
  <joint name="lh_foot_fixed" type="fixed">
    <parent link="lh_shank"/>
    <child link="lh_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0.5 0"/>
  </joint>
  <link name="lh_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="9.8e-05" ixy="0" ixz="0" iyy="9.8e-05" iyz="0" izz="9.8e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
  <joint name="rh_hip_roll" type="revolute">
    <parent link="trunk"/>
    <child link="rh_hip"/>
    <origin xyz="-0.3 -0.15 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="300" velocity="15"/>
  </joint>
  <link name="rh_hip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.000625" ixy="0" ixz="0" iyy="0.000625" iyz="0" izz="0.000625"/>
    </inertial>
  </link>
  <joint name="rh_hip_pitch" type="revolute">
    <parent link="rh_hip"/>
    <child link="rh_thigh"/>
    <origin xyz="0 0 0" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="1.6" effort="300" velocity="15"/>
  </joint>
  <link name="rh_thigh">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="3"/>
      <inertia ixx="0.031825" ixy="0" ixz="0" iyy="0.031825" iyz="0" izz="0.0024"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.04" length="0.35"/></geometry></collision>
  </link>
  <joint name="rh_knee" type="revolute">
    <parent link="rh_thigh"/>
    <child link="rh_shank"/>
    <origin xyz="0 0 -0.35" rpy="0 -1 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="0.1" effort="300" velocity="15"/>
  </joint>
  <link name="rh_shank">
    <inertial>
      <origin xyz="0 0 -0.175"/>
      <mass value="1"/>
      <inertia ixx="0.0104333" ixy="0" ixz="0" iyy="0.0104333" iyz="0" izz="0.00045"/>
    </inertial>
    <collision><origin xyz="0 0 -0.175"/><geometry><cylinder radius="0.03" length="0.35"/></geometry></collision>
  </link>
  <joint name="rh_foot_fixed" type="fixed">
    <parent link="rh_shank"/>
    <child link="rh_foot"/>
    <origin xyz="0 0 -0.35" rpy="0 0.5 0"/>
  </joint>
  <link name="rh_foot">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="9.8e-05" ixy="0" ixz="0" iyy="9.8e-05" iyz="0" izz="9.8e-05"/>
    </inertial>
    <collision><geometry><sphere radius="0.035"/></geometry></collision>
  </link>
</robot>
