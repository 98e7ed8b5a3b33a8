# SPDX-License-Identifier: Apache-2.0
ts_add_module(world
  SOURCES scene.cpp global_poses.cpp furniture.cpp support.cpp goal.cpp pddl_names.cpp world_file.cpp grid_map.cpp
  DEPS ts::core ts::geometry
  PRIVATE_DEPS tinyxml2::tinyxml2)
