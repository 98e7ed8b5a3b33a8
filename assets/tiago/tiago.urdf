<?xml version="1.0"?>
<!-- SPDX-License-Identifier: Apache-2.0 -->
<!--
  PAL Robotics TIAGo (PMB2 base, tiago-arm, wrist-2010, schunk-ft, pal-gripper), written for
  tamp-studio from the numbers in shared/reference/tiago.md (read from PAL's Apache-2.0
  description packages, humble 4.2.4). No meshes: visual and collision geometry are the
  primitives of tiago.md section 2.

  The planar base (x, y, yaw) is not part of this file: base_footprint is the root, and the
  robot model adds the virtual joints base_x_joint, base_y_joint, base_yaw_joint in front of it.
  Wheels, casters and the suspension are fixed (kinematic simulation; see tiago.md 1a).

  Extension: <capsule radius="r" length="l"/> is a capsule along the local z axis (segment
  length l between the two hemisphere centres), as in SDF. It bounds the upstream arm meshes
  (tiago.md section 2, "conservative capsule").
-->
<robot name="tiago">
  <material name="white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="grey"><color rgba="0.35 0.35 0.38 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="orange"><color rgba="0.95 0.5 0.1 1"/></material>

  <!-- ===================== base (PMB2) ===================== -->
  <link name="base_footprint"/>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.0615" rpy="0 0 0"/>
      <geometry><cylinder radius="0.264" length="0.274"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.074" rpy="0 0 0"/>
      <geometry><cylinder radius="0.269" length="0.085"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0615" rpy="0 0 0"/>
      <geometry><cylinder radius="0.27" length="0.28"/></geometry>
    </collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.0985" rpy="0 0 0"/>
  </joint>

  <link name="base_laser_link">
    <visual>
      <origin xyz="-0.036 0 -0.0215" rpy="0 0 0"/>
      <geometry><box size="0.13 0.08 0.089"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="base_laser_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_laser_link"/>
    <origin xyz="0.202 0 -0.004" rpy="0 0 0"/>
  </joint>

  <link name="base_antenna_left_link">
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="base_antenna_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_left_link"/>
    <origin xyz="-0.201 0.1062 0.195" rpy="0 0 0"/>
  </joint>

  <link name="base_antenna_right_link">
    <visual>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.085" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.17"/></geometry>
    </collision>
  </link>
  <joint name="base_antenna_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_right_link"/>
    <origin xyz="-0.201 -0.1062 0.195" rpy="0 0 0"/>
  </joint>

  <link name="wheel_right_link">
    <visual>
      <geometry><cylinder radius="0.0985" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0985" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="wheel_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.2022 0" rpy="-1.5707963267948966 0 0"/>
  </joint>

  <link name="wheel_left_link">
    <visual>
      <geometry><cylinder radius="0.0985" length="0.04"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0985" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="wheel_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.2022 0" rpy="-1.5707963267948966 0 0"/>
  </joint>

  <!-- Caster wheels: swivel (caster_*_1) and roll (caster_*_2) joints folded into one fixed
       transform at zero swivel: (x - 0.016, y, -0.0335 - 0.040), rpy (-pi/2, 0, 0). -->
  <link name="caster_front_right_2_link">
    <visual><geometry><sphere radius="0.025"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="caster_front_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_front_right_2_link"/>
    <origin xyz="0.1535 -0.102 -0.0735" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_front_left_2_link">
    <visual><geometry><sphere radius="0.025"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="caster_front_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_front_left_2_link"/>
    <origin xyz="0.1535 0.102 -0.0735" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_back_right_2_link">
    <visual><geometry><sphere radius="0.025"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="caster_back_right_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_right_2_link"/>
    <origin xyz="-0.1895 -0.102 -0.0735" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="caster_back_left_2_link">
    <visual><geometry><sphere radius="0.025"/></geometry><material name="dark"/></visual>
    <collision><geometry><sphere radius="0.025"/></geometry></collision>
  </link>
  <joint name="caster_back_left_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_back_left_2_link"/>
    <origin xyz="-0.1895 0.102 -0.0735" rpy="-1.5707963267948966 0 0"/>
  </joint>

  <!-- ===================== torso and head ===================== -->
  <link name="torso_fixed_link">
    <visual>
      <origin xyz="0.085 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.40 0.25 0.04"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.25 0.25 0.10"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.085 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.40 0.25 0.04"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.25 0.25 0.10"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193" rpy="0 0 0"/>
  </joint>

  <link name="torso_fixed_column_link">
    <visual>
      <origin xyz="0 0 0.275" rpy="0 0 0"/>
      <geometry><box size="0.18 0.20 0.55"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.275" rpy="0 0 0"/>
      <geometry><box size="0.23 0.23 0.55"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed_column_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_column_link"/>
    <origin xyz="-0.062 0 0.195" rpy="0 0 0"/>
  </joint>

  <link name="torso_lift_link">
    <visual>
      <origin xyz="-0.0229 0.0003 -0.2335" rpy="0 0 0"/>
      <geometry><box size="0.280 0.335 0.467"/></geometry>
      <material name="white"/>
    </visual>
    <visual>
      <origin xyz="0.1595 0 -0.0608" rpy="0 0 0"/>
      <geometry><box size="0.160 0.131 0.122"/></geometry>
      <material name="grey"/>
    </visual>
    <visual>
      <origin xyz="0.1541 0.0143 -0.2117" rpy="0 0 0"/>
      <geometry><box size="0.110 0.111 0.095"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.0229 0.0003 -0.2335" rpy="0 0 0"/>
      <geometry><box size="0.280 0.335 0.467"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1595 0 -0.0608" rpy="0 0 0"/>
      <geometry><box size="0.160 0.131 0.122"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.1541 0.0143 -0.2117" rpy="0 0 0"/>
      <geometry><box size="0.110 0.111 0.095"/></geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="0 0 0.597" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" velocity="0.07" effort="2000"/>
  </joint>

  <!-- ===================== arm (tiago-arm, wrist-2010) ===================== -->
  <link name="arm_1_link">
    <visual>
      <origin xyz="0.07455 0.0123 -0.026" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.0854" length="0.1125"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.07455 0.0123 -0.026" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.0854" length="0.1125"/></geometry>
    </collision>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0.15505 0.014 -0.151" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.748894" velocity="1.95" effort="43"/>
  </joint>

  <link name="arm_2_link">
    <visual>
      <origin xyz="0.0201 0 0.0055" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.0661" length="0.0496"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.0201 0 0.0055" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.0661" length="0.0496"/></geometry>
    </collision>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0.125 0.0195 -0.031" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.090831" velocity="1.95" effort="43"/>
  </joint>

  <link name="arm_3_link">
    <visual>
      <origin xyz="-0.0191 0.0033 -0.11" rpy="0 0 0"/>
      <geometry><capsule radius="0.0696" length="0.225"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.0191 0.0033 -0.11" rpy="0 0 0"/>
      <geometry><capsule radius="0.0696" length="0.225"/></geometry>
    </collision>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.534292" upper="1.570796" velocity="2.35" effort="26"/>
  </joint>

  <link name="arm_4_link">
    <visual>
      <origin xyz="-0.08695 0.0025 0.0233" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.0692" length="0.1775"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.08695 0.0025 0.0233" rpy="0 1.5707963267948966 0"/>
      <geometry><capsule radius="0.0692" length="0.1775"/></geometry>
    </collision>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="-0.02 -0.027 -0.222" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.392699" upper="2.356194" velocity="2.35" effort="26"/>
  </joint>

  <link name="arm_5_link">
    <visual>
      <origin xyz="0 0 0.07765" rpy="0 0 0"/>
      <geometry><capsule radius="0.0662" length="0.1115"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.07765" rpy="0 0 0"/>
      <geometry><capsule radius="0.0662" length="0.1115"/></geometry>
    </collision>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="-0.162 0.02 0.027" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="1.95" effort="3"/>
  </joint>

  <link name="arm_6_link">
    <visual>
      <origin xyz="0.0056 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.048"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.0056 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.048"/></geometry>
    </collision>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0 0 0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.413717" upper="1.413717" velocity="1.76" effort="6.6"/>
  </joint>

  <link name="arm_7_link"/>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/>
    <child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.094395" upper="2.094395" velocity="1.76" effort="6.6"/>
  </joint>

  <link name="arm_tool_link">
    <visual>
      <origin xyz="0.001 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0.001 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.005" length="0.005"/></geometry>
    </collision>
  </link>
  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link"/>
    <child link="arm_tool_link"/>
    <origin xyz="0 0 0.046" rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793"/>
  </joint>

  <!-- ===================== Schunk F/T sensor ===================== -->
  <link name="wrist_ft_link">
    <visual>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <geometry><cylinder radius="0.0225" length="0.0157"/></geometry>
    </collision>
  </link>
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link"/>
    <child link="wrist_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>

  <link name="wrist_ft_tool_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.025" length="0.00975"/></geometry>
    </collision>
  </link>
  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link"/>
    <child link="wrist_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>

  <!-- ===================== PAL gripper ===================== -->
  <link name="gripper_link">
    <visual>
      <origin xyz="0 0 -0.0399" rpy="0 0 0"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0399" rpy="0 0 0"/>
      <geometry><box size="0.103 0.078 0.116"/></geometry>
    </collision>
  </link>
  <joint name="gripper_joint" type="fixed">
    <parent link="wrist_ft_tool_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>

  <link name="gripper_tool_link"/>
  <joint name="gripper_tool_joint" type="fixed">
    <parent link="wrist_ft_tool_link"/>
    <child link="gripper_tool_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>

  <link name="gripper_right_finger_link">
    <visual>
      <origin xyz="0.005 0 -0.165" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.005 0 -0.165" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>
  <joint name="gripper_right_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_right_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.045" velocity="0.05" effort="16"/>
  </joint>

  <link name="gripper_left_finger_link">
    <visual>
      <origin xyz="-0.005 0 -0.165" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.005 0 -0.165" rpy="0 0 0"/>
      <geometry><box size="0.01 0.05 0.11"/></geometry>
    </collision>
  </link>
  <joint name="gripper_left_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="gripper_left_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.045" velocity="0.05" effort="16"/>
  </joint>

  <link name="gripper_grasping_frame"/>
  <joint name="gripper_grasping_frame_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="gripper_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5708 1.5708 0"/>
  </joint>

  <link name="right_fingertip"/>
  <joint name="right_fingertip_joint" type="fixed">
    <parent link="gripper_right_finger_link"/>
    <child link="right_fingertip"/>
    <origin xyz="0 0 -0.2188" rpy="0 0 0"/>
  </joint>
  <link name="left_fingertip"/>
  <joint name="left_fingertip_joint" type="fixed">
    <parent link="gripper_left_finger_link"/>
    <child link="left_fingertip"/>
    <origin xyz="0 0 -0.2188" rpy="0 0 0"/>
  </joint>

  <!-- ===================== head ===================== -->
  <link name="head_1_link">
    <visual>
      <origin xyz="0.010 0 0.0885" rpy="0 0 0"/>
      <geometry><box size="0.160 0.086 0.169"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.010 0 0.0885" rpy="0 0 0"/>
      <geometry><box size="0.160 0.086 0.169"/></geometry>
    </collision>
  </link>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_1_link"/>
    <origin xyz="0.182 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.308997" upper="1.308997" velocity="3.0" effort="5.197"/>
  </joint>

  <link name="head_2_link">
    <visual>
      <origin xyz="0.012 0.0384 0" rpy="0 0 0"/>
      <geometry><box size="0.192 0.173 0.260"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.012 0.0384 0" rpy="0 0 0"/>
      <geometry><box size="0.192 0.173 0.260"/></geometry>
    </collision>
  </link>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/>
    <child link="head_2_link"/>
    <origin xyz="0.005 0 0.098" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.047198" upper="0.785398" velocity="3.0" effort="2.77"/>
  </joint>

  <link name="head_front_camera_link"/>
  <joint name="head_front_camera_joint" type="fixed">
    <parent link="head_2_link"/>
    <child link="head_front_camera_link"/>
    <origin xyz="0.0908 0.08 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="head_front_camera_optical_frame"/>
  <joint name="head_front_camera_optical_joint" type="fixed">
    <parent link="head_front_camera_link"/>
    <child link="head_front_camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
</robot>
