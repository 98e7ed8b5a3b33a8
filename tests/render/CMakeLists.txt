# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_render
  SOURCES test_image.cpp test_camera.cpp test_tessellate.cpp test_renderer.cpp
          test_scene_draw.cpp test_snapshots.cpp snapshot_cases.cpp
  DEPS ts::render)
