# SPDX-License-Identifier: Apache-2.0
ts_add_module(ik
  SOURCES ik_solver.cpp
  DEPS ts::core ts::robot Eigen3::Eigen
  PRIVATE_DEPS ts::nlopt)
