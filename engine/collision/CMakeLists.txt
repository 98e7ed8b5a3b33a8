# SPDX-License-Identifier: Apache-2.0
ts_add_module(collision
  SOURCES collision_world.cpp scene_collision.cpp
  DEPS ts::core ts::geometry ts::world
  PRIVATE_DEPS ts::bullet)
