# SPDX-License-Identifier: Apache-2.0
ts_add_module(nav
  SOURCES grid_planner.cpp lattice_planner.cpp path_follower.cpp
  DEPS ts::core)
