# SPDX-License-Identifier: Apache-2.0
# test_urdfdom reads the files with urdfdom directly too (the FK cross-check's reference).
ts_add_gtest(test_robot
  SOURCES test_kinematics.cpp test_urdf.cpp test_urdfdom.cpp test_srdf.cpp test_tiago_compatible.cpp
  DEPS ts::robot ts::urdfdom)
