# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_nav
  SOURCES test_grid_planner.cpp test_lattice_planner.cpp test_path_follower.cpp
  DEPS ts::nav
  LABELS nav)
