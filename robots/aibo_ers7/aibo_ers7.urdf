<?xml version="1.0"?>
<!--
  Sony AIBO ERS-7 for wearlab: body, four 3-joint legs, paw balls, and the head, neck and tail
  as fixed (lumped) links. Every number below is sourced in SOURCES.md (same folder); the tags
  in brackets name the sources of ../../../shared/references/aibo-ers7.md (sections given there).

  Frames and units: SI (m, kg, rad, N·m, rad/s). Body frame x forward, y left, z up, origin
  midway between the four J1 axes (Tekkotsu BaseFrame [TK-KIN]). At zero joint angles the legs
  point straight down.

  Joint coordinates are the robot's own OPEN-R / URBI joint values (Tekkotsu's DH chain
  [TK-KIN]): J1 (legXX1, rotator) positive swings the paw away from the body's middle (forward
  on front legs, backward on hind legs); J2 (legXX2, elevator) positive abducts; J3 (legXX3,
  knee) positive bends the knee. The axes below are mirrored front/hind and left/right so that
  one angle means the mirrored motion on every leg.

  Joint limits: Sony's software limits (OPEN-R Model Information 2.1.1 [SONY-MI7]), J1 split
  front/rear as in Sony's two-joint table and Tekkotsu outputRanges [TK-INFO]: front
  [-115, 130] deg, hind [-130, 115] deg; J2 [-10, 88] deg; J3 [-25, 122] deg.
  Velocity limits: Tekkotsu MaxOutputSpeed read as rad/s (J1 4.86510529, J2/J3 5.27962099;
  the header says rad/ms; the rad/s reading is UNCONFIRMED). Effort limits: Webots maxTorque
  5.4542 N·m [WB] (UNCONFIRMED as a Sony figure).

  Masses: body 0.613 kg, J1 link 0.05 kg, upper leg 0.073 kg, lower leg 0.073 kg, neck
  0.015 kg, head 0.21 kg (head, head pan and ears lumped) and tail 0.006 kg, all from the Webots
  model [WB]: 1.628 kg in total (SOURCES.md, section 4). Inertias are those of uniform solids
  filling each link's collision primitive (or, for links without collision geometry, its visual
  primitive), about the centre of mass.

  Collision geometry: a box for the body, the head, each upper and lower leg, and a sphere per
  paw (paw links pawXX, fixed to the lower leg, origin at the paw-ball centre). J1 links, neck
  and tail have none (they are enclosed by, or sit above, the body). Visual meshes are written
  by scripts/make_aibo_meshes.py; mesh file names are relative to this file's folder.
-->
<robot name="aibo_ers7">
  <!-- body: Webots PHXBODY mass and centre of mass [WB]; inertia of the collision box -->
  <link name="body">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="0.613"/>
      <inertia ixx="0.000837766666667" ixy="0" ixz="0" iyy="0.00309692708333" iyz="0" izz="0.00291302708333"/>
    </inertial>
    <visual>
      <origin xyz="-0.0025 0 0.005" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/body.obj"/></geometry>
    </visual>
    <!-- 225 x 80 x 100 mm: x -0.115..0.110, y -0.040..0.040 (inside the legs, whose hips sit at
         y = +-0.0625), z -0.045..0.055 (Webots body mesh extents, narrowed to clear the legs) -->
    <collision>
      <origin xyz="-0.0025 0 0.005" rpy="0 0 0"/>
      <geometry><box size="0.225 0.08 0.1"/></geometry>
    </collision>
  </link>

  <!-- ===== leg LF (left front) ===== -->
  <!-- J1 rotator: axis through the hip, +-65 mm fore-aft, +-62.5 mm lateral [TK-KIN, WB] -->
  <joint name="legLF1" type="revolute">
    <parent link="body"/>
    <child link="legLF1_link"/>
    <origin xyz="0.065 0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0071286398" upper="2.2689280276" effort="5.4542" velocity="4.86510529"/>
  </joint>
  <!-- J1 link: Webots PHXFORELEG_J1 / PHXHINDLEG_J1 mass, cylinder r 32 mm h 10 mm about y [WB] -->
  <link name="legLF1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.32166666667e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32166666667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
      <geometry><cylinder radius="0.032" length="0.01"/></geometry>
    </visual>
  </link>
  <!-- J2 elevator: same point as J1 (the J1 and J2 axes cross) [TK-KIN, WB] -->
  <joint name="legLF2" type="revolute">
    <parent link="legLF1_link"/>
    <child link="legLF2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745329252" upper="1.5358897418" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- upper leg: Webots mass and centre of mass (0, 0, -0.04) [WB]; no collision shape: only
       paws, lower legs, body and head meet the ground (docs/simulated-robot.md, "Contacts") -->
  <link name="legLF2_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.073"/>
      <inertia ixx="3.04714166667e-05" ixy="0" ixz="0" iyy="3.23268333333e-05" iyz="0" izz="1.13940833333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0045 0.00235 -0.03475" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
    </visual>
  </link>
  <!-- J3 knee: 9 mm forward, 4.7 mm outward, 69.5 mm below the hip [RS-GEO tLeg, WB, TK-KIN] -->
  <joint name="legLF3" type="revolute">
    <parent link="legLF2_link"/>
    <child link="legLF3_link"/>
    <origin xyz="0.009 0.0047 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.436332313" upper="2.1293016874" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- lower leg: Webots mass [WB], centre of mass 40 mm from the knee [WB] on the knee-paw line;
       collision box 26 x 28 x 40 mm along the knee-paw line, 5..45 mm from the knee
       (ending 20 mm short of the paw centre; 26 mm deep, it reaches the ground behind
       the paw in the thesis gaits: docs/simulated-robot.md, "The front lower legs on the ground") -->
  <link name="legLF3_link">
    <inertial>
      <origin xyz="-0.00307488645091 0 -0.0398816382978" rpy="0 0.0769480737973 0"/>
      <mass value="0.073"/>
      <inertia ixx="1.45026666667e-05" ixy="0" ixz="0" iyy="1.38456666667e-05" iyz="0" izz="8.88166666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.00192180403182 0 -0.0249260239361" rpy="0 0.0769480737973 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.00192180403182 0 -0.0249260239361" rpy="0 0.0769480737973 0"/>
      <geometry><box size="0.026 0.028 0.04"/></geometry>
    </collision>
  </link>
  <!-- paw ball centre: Tekkotsu LFrFootFrame 65.434 mm at 4.4088 deg from the
       thigh's downward direction, towards the body's middle [TK-KIN] -->
  <joint name="pawLF_fixed" type="fixed">
    <parent link="legLF3_link"/>
    <child link="pawLF"/>
    <origin xyz="-0.005030053 0 -0.065240378" rpy="0 0 0"/>
  </joint>
  <!-- paw ball: radius 23.433 / 2 mm (Tekkotsu ERS7Info BallOfFootRadius [TK-INFO]); its mass
       is part of the lower leg's -->
  <link name="pawLF">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </collision>
  </link>

  <!-- ===== leg RF (right front) ===== -->
  <!-- J1 rotator: axis through the hip, +-65 mm fore-aft, +-62.5 mm lateral [TK-KIN, WB] -->
  <joint name="legRF1" type="revolute">
    <parent link="body"/>
    <child link="legRF1_link"/>
    <origin xyz="0.065 -0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.0071286398" upper="2.2689280276" effort="5.4542" velocity="4.86510529"/>
  </joint>
  <!-- J1 link: Webots PHXFORELEG_J1 / PHXHINDLEG_J1 mass, cylinder r 32 mm h 10 mm about y [WB] -->
  <link name="legRF1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.32166666667e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32166666667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
      <geometry><cylinder radius="0.032" length="0.01"/></geometry>
    </visual>
  </link>
  <!-- J2 elevator: same point as J1 (the J1 and J2 axes cross) [TK-KIN, WB] -->
  <joint name="legRF2" type="revolute">
    <parent link="legRF1_link"/>
    <child link="legRF2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.1745329252" upper="1.5358897418" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- upper leg: Webots mass and centre of mass (0, 0, -0.04) [WB]; no collision shape: only
       paws, lower legs, body and head meet the ground (docs/simulated-robot.md, "Contacts") -->
  <link name="legRF2_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.073"/>
      <inertia ixx="3.04714166667e-05" ixy="0" ixz="0" iyy="3.23268333333e-05" iyz="0" izz="1.13940833333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0045 -0.00235 -0.03475" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
    </visual>
  </link>
  <!-- J3 knee: 9 mm forward, 4.7 mm outward, 69.5 mm below the hip [RS-GEO tLeg, WB, TK-KIN] -->
  <joint name="legRF3" type="revolute">
    <parent link="legRF2_link"/>
    <child link="legRF3_link"/>
    <origin xyz="0.009 -0.0047 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.436332313" upper="2.1293016874" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- lower leg: Webots mass [WB], centre of mass 40 mm from the knee [WB] on the knee-paw line;
       collision box 26 x 28 x 40 mm along the knee-paw line, 5..45 mm from the knee
       (ending 20 mm short of the paw centre; 26 mm deep, it reaches the ground behind
       the paw in the thesis gaits: docs/simulated-robot.md, "The front lower legs on the ground") -->
  <link name="legRF3_link">
    <inertial>
      <origin xyz="-0.00307488645091 0 -0.0398816382978" rpy="0 0.0769480737973 0"/>
      <mass value="0.073"/>
      <inertia ixx="1.45026666667e-05" ixy="0" ixz="0" iyy="1.38456666667e-05" iyz="0" izz="8.88166666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="-0.00192180403182 0 -0.0249260239361" rpy="0 0.0769480737973 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.00192180403182 0 -0.0249260239361" rpy="0 0.0769480737973 0"/>
      <geometry><box size="0.026 0.028 0.04"/></geometry>
    </collision>
  </link>
  <!-- paw ball centre: Tekkotsu RFrFootFrame 65.434 mm at 4.4088 deg from the
       thigh's downward direction, towards the body's middle [TK-KIN] -->
  <joint name="pawRF_fixed" type="fixed">
    <parent link="legRF3_link"/>
    <child link="pawRF"/>
    <origin xyz="-0.005030053 0 -0.065240378" rpy="0 0 0"/>
  </joint>
  <!-- paw ball: radius 23.433 / 2 mm (Tekkotsu ERS7Info BallOfFootRadius [TK-INFO]); its mass
       is part of the lower leg's -->
  <link name="pawRF">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </collision>
  </link>

  <!-- ===== leg LH (left hind) ===== -->
  <!-- J1 rotator: axis through the hip, +-65 mm fore-aft, +-62.5 mm lateral [TK-KIN, WB] -->
  <joint name="legLH1" type="revolute">
    <parent link="body"/>
    <child link="legLH1_link"/>
    <origin xyz="-0.065 0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689280276" upper="2.0071286398" effort="5.4542" velocity="4.86510529"/>
  </joint>
  <!-- J1 link: Webots PHXFORELEG_J1 / PHXHINDLEG_J1 mass, cylinder r 32 mm h 10 mm about y [WB] -->
  <link name="legLH1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.32166666667e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32166666667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
      <geometry><cylinder radius="0.032" length="0.01"/></geometry>
    </visual>
  </link>
  <!-- J2 elevator: same point as J1 (the J1 and J2 axes cross) [TK-KIN, WB] -->
  <joint name="legLH2" type="revolute">
    <parent link="legLH1_link"/>
    <child link="legLH2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1745329252" upper="1.5358897418" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- upper leg: Webots mass and centre of mass (0, 0, -0.04) [WB]; no collision shape: only
       paws, lower legs, body and head meet the ground (docs/simulated-robot.md, "Contacts") -->
  <link name="legLH2_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.073"/>
      <inertia ixx="3.04714166667e-05" ixy="0" ixz="0" iyy="3.31541666667e-05" iyz="0" izz="1.22214166667e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.0045 0.00235 -0.03475" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
    </visual>
  </link>
  <!-- J3 knee: 9 mm backward, 4.7 mm outward, 69.5 mm below the hip [RS-GEO tLeg, WB, TK-KIN] -->
  <joint name="legLH3" type="revolute">
    <parent link="legLH2_link"/>
    <child link="legLH3_link"/>
    <origin xyz="-0.009 0.0047 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.436332313" upper="2.1293016874" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- lower leg: Webots mass [WB], centre of mass 40 mm from the knee [WB] on the knee-paw line;
       collision box 26 x 28 x 40 mm along the knee-paw line, 5..45 mm from the knee
       (ending 20 mm short of the paw centre, meant to leave only the paw on the ground) -->
  <link name="legLH3_link">
    <inertial>
      <origin xyz="0.00800002784442 0 -0.0391918302008" rpy="0 -0.201358631255 0"/>
      <mass value="0.073"/>
      <inertia ixx="1.45026666667e-05" ixy="0" ixz="0" iyy="1.38456666667e-05" iyz="0" izz="8.88166666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.00500001740276 0 -0.0244948938755" rpy="0 -0.201358631255 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.00500001740276 0 -0.0244948938755" rpy="0 -0.201358631255 0"/>
      <geometry><box size="0.026 0.028 0.04"/></geometry>
    </collision>
  </link>
  <!-- paw ball centre: Tekkotsu LBkFootFrame 67.647 mm at 11.537 deg from the
       thigh's downward direction, towards the body's middle [TK-KIN] -->
  <joint name="pawLH_fixed" type="fixed">
    <parent link="legLH3_link"/>
    <child link="pawLH"/>
    <origin xyz="0.013529447 0 -0.066280243" rpy="0 0 0"/>
  </joint>
  <!-- paw ball: radius 23.433 / 2 mm (Tekkotsu ERS7Info BallOfFootRadius [TK-INFO]); its mass
       is part of the lower leg's -->
  <link name="pawLH">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </collision>
  </link>

  <!-- ===== leg RH (right hind) ===== -->
  <!-- J1 rotator: axis through the hip, +-65 mm fore-aft, +-62.5 mm lateral [TK-KIN, WB] -->
  <joint name="legRH1" type="revolute">
    <parent link="body"/>
    <child link="legRH1_link"/>
    <origin xyz="-0.065 -0.0625 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2689280276" upper="2.0071286398" effort="5.4542" velocity="4.86510529"/>
  </joint>
  <!-- J1 link: Webots PHXFORELEG_J1 / PHXHINDLEG_J1 mass, cylinder r 32 mm h 10 mm about y [WB] -->
  <link name="legRH1_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="1.32166666667e-05" ixy="0" ixz="0" iyy="2.56e-05" iyz="0" izz="1.32166666667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963268 0 0"/>
      <geometry><cylinder radius="0.032" length="0.01"/></geometry>
    </visual>
  </link>
  <!-- J2 elevator: same point as J1 (the J1 and J2 axes cross) [TK-KIN, WB] -->
  <joint name="legRH2" type="revolute">
    <parent link="legRH1_link"/>
    <child link="legRH2_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.1745329252" upper="1.5358897418" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- upper leg: Webots mass and centre of mass (0, 0, -0.04) [WB]; no collision shape: only
       paws, lower legs, body and head meet the ground (docs/simulated-robot.md, "Contacts") -->
  <link name="legRH2_link">
    <inertial>
      <origin xyz="0 0 -0.04" rpy="0 0 0"/>
      <mass value="0.073"/>
      <inertia ixx="3.04714166667e-05" ixy="0" ixz="0" iyy="3.31541666667e-05" iyz="0" izz="1.22214166667e-05"/>
    </inertial>
    <visual>
      <origin xyz="-0.0045 -0.00235 -0.03475" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/upper_leg.obj"/></geometry>
    </visual>
  </link>
  <!-- J3 knee: 9 mm backward, 4.7 mm outward, 69.5 mm below the hip [RS-GEO tLeg, WB, TK-KIN] -->
  <joint name="legRH3" type="revolute">
    <parent link="legRH2_link"/>
    <child link="legRH3_link"/>
    <origin xyz="-0.009 -0.0047 -0.0695" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.436332313" upper="2.1293016874" effort="5.4542" velocity="5.27962099"/>
  </joint>
  <!-- lower leg: Webots mass [WB], centre of mass 40 mm from the knee [WB] on the knee-paw line;
       collision box 26 x 28 x 40 mm along the knee-paw line, 5..45 mm from the knee
       (ending 20 mm short of the paw centre, meant to leave only the paw on the ground) -->
  <link name="legRH3_link">
    <inertial>
      <origin xyz="0.00800002784442 0 -0.0391918302008" rpy="0 -0.201358631255 0"/>
      <mass value="0.073"/>
      <inertia ixx="1.45026666667e-05" ixy="0" ixz="0" iyy="1.38456666667e-05" iyz="0" izz="8.88166666667e-06"/>
    </inertial>
    <visual>
      <origin xyz="0.00500001740276 0 -0.0244948938755" rpy="0 -0.201358631255 0"/>
      <geometry><mesh filename="meshes/lower_leg.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.00500001740276 0 -0.0244948938755" rpy="0 -0.201358631255 0"/>
      <geometry><box size="0.026 0.028 0.04"/></geometry>
    </collision>
  </link>
  <!-- paw ball centre: Tekkotsu RBkFootFrame 67.647 mm at 11.537 deg from the
       thigh's downward direction, towards the body's middle [TK-KIN] -->
  <joint name="pawRH_fixed" type="fixed">
    <parent link="legRH3_link"/>
    <child link="pawRH"/>
    <origin xyz="0.013529447 0 -0.066280243" rpy="0 0 0"/>
  </joint>
  <!-- paw ball: radius 23.433 / 2 mm (Tekkotsu ERS7Info BallOfFootRadius [TK-INFO]); its mass
       is part of the lower leg's -->
  <link name="pawRH">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.0117165"/></geometry>
    </collision>
  </link>

  <!-- ===== head, neck and tail: fixed at neck tilt = pan = head tilt = 0, tail tilt/pan = 0 ===== -->
  <!-- neck: base at the neck-tilt axis, 67.5 mm forward and 19.5 mm above the body origin
       [TK-KIN NECK:tilt r, d]; Webots NECK_TILT mass 0.015 kg on the axis [WB]; inertia of a
       cylinder r 15 mm, 80 mm long -->
  <joint name="neck_fixed" type="fixed">
    <parent link="body"/>
    <child link="neck"/>
    <origin xyz="0.0675 0 0.0195" rpy="0 0 0"/>
  </joint>
  <link name="neck">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.015"/>
      <inertia ixx="8.84375e-06" ixy="0" ixz="0" iyy="8.84375e-06" iyz="0" izz="1.6875e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.08"/></geometry>
    </visual>
  </link>
  <!-- head: origin at the head-tilt axis, 80 mm above the neck-tilt axis [TK-KIN NECK:nod d;
       RS-DEF NECK_LENGTH]; the face (camera plane) 81.06 mm forward of it [TK-KIN, RS-DEF
       FACE_LENGTH]; Webots PHXHEAD 0.19 kg 40 mm ahead of the axis, PHXHEADBASE 0.01 kg on it and
       two 0.005 kg ears, lumped [WB]; box 105 x 80 x 75 mm from 20 mm behind the axis -->
  <joint name="head_fixed" type="fixed">
    <parent link="neck"/>
    <child link="head"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial>
      <origin xyz="0.0356667 0 0.00069" rpy="0 0 0"/>
      <mass value="0.21"/>
      <inertia ixx="0.000210437" ixy="0" ixz="0" iyy="0.000291375" iyz="0" izz="0.000304937"/>
    </inertial>
    <visual>
      <origin xyz="0.0325 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/head.obj"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.0325 0 0" rpy="0 0 0"/>
      <geometry><box size="0.105 0.08 0.075"/></geometry>
    </collision>
  </link>
  <!-- tail: base at the tail-tilt axis, 102 mm behind and 33 mm above the body origin
       [TK-KIN TAIL:tilt r, d]; Webots PHXTAIL and TAIL_TILT 0.006 kg on the axis [WB]; drawn as
       a cylinder r 8 mm, 60 mm long, pointing up and back at 45 deg -->
  <joint name="tail_fixed" type="fixed">
    <parent link="body"/>
    <child link="tail"/>
    <origin xyz="-0.102 0 0.033" rpy="0 0 0"/>
  </joint>
  <link name="tail">
    <inertial>
      <origin xyz="0 0 0" rpy="0 -0.7853981634 0"/>
      <mass value="0.006"/>
      <inertia ixx="1.896e-06" ixy="0" ixz="0" iyy="1.896e-06" iyz="0" izz="1.92e-07"/>
    </inertial>
    <visual>
      <origin xyz="-0.0212132034356 0 0.0212132034356" rpy="0 -0.7853981634 0"/>
      <geometry><cylinder radius="0.008" length="0.06"/></geometry>
    </visual>
  </link>
</robot>
