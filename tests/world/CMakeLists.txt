# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_world
  SOURCES test_scene.cpp test_support.cpp test_support_index.cpp test_world_file.cpp
          test_grid_map.cpp
          test_fuzz_regressions.cpp test_goal_pins.cpp test_goals.cpp
  DEPS ts::world)
