# SPDX-License-Identifier: Apache-2.0
add_library(ts_cli STATIC
  cli.cpp commands.cpp
  cmd_plan.cpp cmd_check.cpp cmd_solve.cpp cmd_render.cpp
  bench_pddl.cpp bench_collision.cpp bench_ik.cpp bench_motion.cpp bench_tamp.cpp
  bench_render.cpp)
target_include_directories(ts_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ts_cli PUBLIC ts::options ts::core)
target_link_libraries(ts_cli PRIVATE CLI11::CLI11)
target_compile_definitions(ts_cli PRIVATE TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          TS_SHARED_DIR="${TS_SHARED_DIR}")
# Engine modules the subcommands use; linked when present.
target_link_libraries(ts_cli PUBLIC ts::pddl ts::geometry ts::world ts::collision ts::robot
                                     ts::ik ts::motion ts::nav ts::tamp ts::render)

add_executable(tamp main.cpp)
target_link_libraries(tamp PRIVATE ts_cli)
install(TARGETS tamp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
