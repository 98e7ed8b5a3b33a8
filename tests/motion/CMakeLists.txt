# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_motion
  SOURCES test_trajectory.cpp test_path_smoothing.cpp test_arm_planner.cpp test_robot_validity.cpp
  DEPS ts::motion
  LABELS motion)
