# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_robot SOURCES test_kinematics.cpp test_urdf.cpp DEPS ts::robot)
