<?xml version="1.0"?>
<!--
  humanoid15: babble's stand-in for the 15-DOF humanoid of Rolf, Steil and Gienger (2010),
  Section IV-D. It has the joint layout and dimensions of JVRC-1, an open virtual HRP-class
  humanoid (jrl-umi3218/jvrc_description, urdf/jvrc1.urdf, BSD-2-Clause), reduced to the upper
  body: the virtual hip (height hip_z, then yaw, pitch, roll), the head pan, and five joints per
  arm. Written for babble from the table in shared/robots/humanoid15.md; no meshes, no inertia.

  Conventions (URDF): child = parent * Trans(xyz) * Rz(yaw) Ry(pitch) Rx(roll) * motion; every
  origin here has rpy = 0 and every axis lies along x, y or z. Metres and radians. The root
  link "base" is the pelvis at hip height 0; x points forward, y to the robot's left, z up.
  The wrist joints (R_WRIST_R, R_WRIST_Y and the left ones) are fixed at 0, so the hand links
  r_wrist / l_wrist coincide with the ELBOW_Y frames. effort and velocity are placeholders the
  format requires; babble ignores them.

  The right hand point is (0, 0.033, -0.084) in the r_wrist (= R_ELBOW_Y) frame, the thumb base
  of the JVRC-1 hand: off the forearm axis, so that the forearm roll moves it.
-->
<robot name="humanoid15">
  <link name="base"/>
  <link name="PELVIS"/>
  <link name="WAIST_Y_S"/>
  <link name="WAIST_P_S"/>
  <link name="WAIST_R_S"/>
  <link name="NECK_Y_S"/>
  <link name="R_SHOULDER_P_S"/>
  <link name="R_SHOULDER_R_S"/>
  <link name="R_SHOULDER_Y_S"/>
  <link name="R_ELBOW_P_S"/>
  <link name="R_ELBOW_Y_S"/>
  <link name="R_WRIST_R_S"/>
  <link name="r_wrist"/>
  <link name="L_SHOULDER_P_S"/>
  <link name="L_SHOULDER_R_S"/>
  <link name="L_SHOULDER_Y_S"/>
  <link name="L_ELBOW_P_S"/>
  <link name="L_ELBOW_Y_S"/>
  <link name="L_WRIST_R_S"/>
  <link name="l_wrist"/>
  <joint name="hip_z" type="prismatic">
    <parent link="base"/>
    <child link="PELVIS"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.02" effort="100" velocity="10"/>
  </joint>
  <joint name="WAIST_Y" type="revolute">
    <parent link="PELVIS"/>
    <child link="WAIST_Y_S"/>
    <origin xyz="0 0 0.192" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785398" upper="0.785398" effort="100" velocity="10"/>
  </joint>
  <joint name="WAIST_P" type="revolute">
    <parent link="WAIST_Y_S"/>
    <child link="WAIST_P_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="1.047198" effort="100" velocity="10"/>
  </joint>
  <joint name="WAIST_R" type="revolute">
    <parent link="WAIST_P_S"/>
    <child link="WAIST_R_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.872665" upper="0.872665" effort="100" velocity="10"/>
  </joint>
  <joint name="NECK_Y" type="revolute">
    <parent link="WAIST_R_S"/>
    <child link="NECK_Y_S"/>
    <origin xyz="-0.003 0 0.453" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.221730" upper="1.221730" effort="100" velocity="10"/>
  </joint>
  <joint name="R_SHOULDER_P" type="revolute">
    <parent link="WAIST_R_S"/>
    <child link="R_SHOULDER_P_S"/>
    <origin xyz="0 -0.24 0.33" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" effort="100" velocity="10"/>
  </joint>
  <joint name="R_SHOULDER_R" type="revolute">
    <parent link="R_SHOULDER_P_S"/>
    <child link="R_SHOULDER_R_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.745329" upper="0.174533" effort="100" velocity="10"/>
  </joint>
  <joint name="R_SHOULDER_Y" type="revolute">
    <parent link="R_SHOULDER_R_S"/>
    <child link="R_SHOULDER_Y_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="100" velocity="10"/>
  </joint>
  <joint name="R_ELBOW_P" type="revolute">
    <parent link="R_SHOULDER_Y_S"/>
    <child link="R_ELBOW_P_S"/>
    <origin xyz="0.004 0 -0.305" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.530727" upper="0" effort="100" velocity="10"/>
  </joint>
  <joint name="R_ELBOW_Y" type="revolute">
    <parent link="R_ELBOW_P_S"/>
    <child link="R_ELBOW_Y_S"/>
    <origin xyz="-0.004 0 -0.239" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.919862" upper="1.919862" effort="100" velocity="10"/>
  </joint>
  <joint name="R_WRIST_R" type="fixed">
    <parent link="R_ELBOW_Y_S"/>
    <child link="R_WRIST_R_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="R_WRIST_Y" type="fixed">
    <parent link="R_WRIST_R_S"/>
    <child link="r_wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="L_SHOULDER_P" type="revolute">
    <parent link="WAIST_R_S"/>
    <child link="L_SHOULDER_P_S"/>
    <origin xyz="0 0.24 0.33" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141593" upper="1.047198" effort="100" velocity="10"/>
  </joint>
  <joint name="L_SHOULDER_R" type="revolute">
    <parent link="L_SHOULDER_P_S"/>
    <child link="L_SHOULDER_R_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.174533" upper="1.745329" effort="100" velocity="10"/>
  </joint>
  <joint name="L_SHOULDER_Y" type="revolute">
    <parent link="L_SHOULDER_R_S"/>
    <child link="L_SHOULDER_Y_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="100" velocity="10"/>
  </joint>
  <joint name="L_ELBOW_P" type="revolute">
    <parent link="L_SHOULDER_Y_S"/>
    <child link="L_ELBOW_P_S"/>
    <origin xyz="0.004 0 -0.305" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.530727" upper="0" effort="100" velocity="10"/>
  </joint>
  <joint name="L_ELBOW_Y" type="revolute">
    <parent link="L_ELBOW_P_S"/>
    <child link="L_ELBOW_Y_S"/>
    <origin xyz="-0.004 0 -0.239" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.919862" upper="1.919862" effort="100" velocity="10"/>
  </joint>
  <joint name="L_WRIST_R" type="fixed">
    <parent link="L_ELBOW_Y_S"/>
    <child link="L_WRIST_R_S"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="L_WRIST_Y" type="fixed">
    <parent link="L_WRIST_R_S"/>
    <child link="l_wrist"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>
