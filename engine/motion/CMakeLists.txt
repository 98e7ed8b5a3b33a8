# SPDX-License-Identifier: Apache-2.0
ts_add_module(motion
  SOURCES joint_space.cpp path_smoothing.cpp trajectory.cpp arm_planner.cpp robot_validity.cpp
  DEPS ts::core ts::robot ts::collision
  PRIVATE_DEPS ts::ompl)
