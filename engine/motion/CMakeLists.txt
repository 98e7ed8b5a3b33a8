# SPDX-License-Identifier: Apache-2.0
ts_add_module(motion
  SOURCES joint_space.cpp path_smoothing.cpp trajectory.cpp arm_planner.cpp
  DEPS ts::core
  PRIVATE_DEPS ts::ompl)
