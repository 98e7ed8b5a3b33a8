# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_ik SOURCES test_ik_solver.cpp test_robot_collision.cpp test_grasp.cpp
  test_ik_library.cpp
  DEPS ts::ik ts::robot ts::collision)
