# SPDX-License-Identifier: Apache-2.0
ts_add_module(ik
  SOURCES ik_solver.cpp robot_collision.cpp grasp.cpp
  DEPS ts::core ts::robot ts::geometry ts::collision Eigen3::Eigen
  PRIVATE_DEPS ts::nlopt)
