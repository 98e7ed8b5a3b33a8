# SPDX-License-Identifier: Apache-2.0
# The loop, symbolic state, inference and records with the mock backend: the core library only
# (no world, collision, IK or motion in the link).
ts_add_gtest(test_tamp_core
  SOURCES test_symbolic_state.cpp test_inference.cpp test_loop.cpp
          test_execution_record.cpp test_execution_metrics.cpp test_pddl_loop.cpp test_pins.cpp test_support_chain.cpp
  DEPS ts::tamp_core)
# The geometric backend on bundled worlds, and the replay of records over a world.
ts_add_gtest(test_tamp_geometry
  SOURCES test_geometric.cpp test_replay.cpp test_solve_request.cpp test_reach.cpp
  DEPS ts::tamp_geometry)
# `tamp export-ros` (issue 18): a tabletop run as ROS 2 messages, read back with yaml-cpp; the
# command's exit codes.
ts_add_gtest(test_ros_export SOURCES test_ros_export.cpp DEPS ts::tamp_geometry yaml-cpp TIMEOUT 600)
target_compile_definitions(test_ros_export PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
add_dependencies(test_ros_export tamp)
# --robot and <robot urdf=...> (issue 18): a xacro-style TIAGo plans like the bundled one.
ts_add_gtest(test_user_robot SOURCES test_user_robot.cpp DEPS ts::core TIMEOUT 600)
target_include_directories(test_user_robot PRIVATE "${PROJECT_SOURCE_DIR}/tests/robot")
target_compile_definitions(test_user_robot PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
add_dependencies(test_user_robot tamp)
