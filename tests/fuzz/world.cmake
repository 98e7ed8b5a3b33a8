# SPDX-License-Identifier: Apache-2.0
# World-file loader and mesh import fuzzers. Seeds: worlds/*.xml. Crash inputs go in
# regressions/fuzz_world/ and regressions/fuzz_world_mesh/ (named with the mesh format as the
# extension); test_world (FuzzRegressions.*) replays both folders.
if(TARGET ts_world)
  ts_add_fuzzer(fuzz_world SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_world.cpp" DEPS ts::world)
endif()
if(TARGET ts_geometry)
  ts_add_fuzzer(fuzz_world_mesh SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_world_mesh.cpp"
                DEPS ts::geometry)
endif()
