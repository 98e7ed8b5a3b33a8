# SPDX-License-Identifier: Apache-2.0
# Two executables behind one command line (issue 16 section 2):
# - tamp: the light front end. It links the PDDL library only and answers plan, validate,
#   bench pddl, --help and --version itself, so those cost what their work costs (no GL,
#   LLVM, OMPL, assimp, Bullet or Boost loaded at start).
# - tamp-engine: every subcommand (the full CLI, same options). tamp execs it for check, solve,
#   render, export-pddl, export-ros and the geometric benchmarks. It lives next to tamp in the
#   build tree and in ${libexecdir}/tamp-studio when installed (engine_exec.cpp finds it).

# The parts both executables share: argument parsing, exit codes, help, plan/validate and
# bench pddl.
add_library(ts_cli_base STATIC cli.cpp cmd_plan.cpp bench_pddl.cpp bench_command.cpp bench_startup.cpp
                        engine_exec.cpp)
target_include_directories(ts_cli_base PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ts_cli_base PUBLIC ts::options ts::core ts::pddl)
target_link_libraries(ts_cli_base PRIVATE CLI11::CLI11)
target_compile_definitions(ts_cli_base PRIVATE TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               TS_SHARED_DIR="${TS_SHARED_DIR}"
                                               TS_LIBEXEC_SUBDIR="${CMAKE_INSTALL_LIBEXECDIR}/tamp-studio")

# An object library: whoever links it (tamp-engine, test_render_record) gets every object,
# the engine's command table (commands.cpp) included, whatever the static link order.
add_library(ts_cli OBJECT
  commands.cpp
  cmd_check.cpp cmd_solve.cpp cmd_render.cpp cmd_export_ros.cpp robot_args.cpp
  bench_collision.cpp bench_ik.cpp bench_motion.cpp bench_tamp.cpp bench_render.cpp)
target_link_libraries(ts_cli PUBLIC ts_cli_base)
target_link_libraries(ts_cli PRIVATE CLI11::CLI11)
target_compile_definitions(ts_cli PRIVATE TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                          TS_SHARED_DIR="${TS_SHARED_DIR}")
# Engine modules the subcommands use; linked when present.
target_link_libraries(ts_cli PUBLIC ts::geometry ts::world ts::collision ts::robot
                                     ts::ik ts::motion ts::nav ts::tamp ts::render)

add_executable(tamp-engine main.cpp)
target_link_libraries(tamp-engine PRIVATE ts_cli)
install(TARGETS tamp-engine RUNTIME DESTINATION "${CMAKE_INSTALL_LIBEXECDIR}/tamp-studio")

add_executable(tamp main_light.cpp commands_light.cpp)
target_link_libraries(tamp PRIVATE ts_cli_base)
# `tamp` is the whole CLI: building it builds the engine it forwards to.
add_dependencies(tamp tamp-engine)
install(TARGETS tamp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
