# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_collision
  SOURCES test_signed_distance.cpp test_collision_world.cpp test_scene_collision.cpp
          test_bundled_worlds.cpp
  DEPS ts::collision ts::world)
