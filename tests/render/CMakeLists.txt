# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_render
  SOURCES test_image.cpp test_camera.cpp test_tessellate.cpp test_renderer.cpp
          test_scene_draw.cpp test_snapshots.cpp snapshot_cases.cpp
  DEPS ts::render)
# Moments of a fixed-seed tabletop solve as goldens, and `tamp render --record` itself.
ts_add_gtest(test_render_record
  SOURCES test_render_record.cpp
  DEPS ts_cli ts::render ts::tamp ts::robot ts::world)
target_compile_definitions(test_render_record PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
add_dependencies(test_render_record tamp)
