# SPDX-License-Identifier: Apache-2.0
# The task-and-motion loop in two libraries:
# - ts_tamp_core: symbolic state, inference, events, execution records and their metrics, the
#   task planners and the loop. Needs no geometry: the loop talks to a Backend (tests use a
#   mock one). It uses world/goal_pin.h, a header of plain values, and links no world module.
# - ts_tamp_geometry: the geometric backend (world, collision, IK, motion, navigation), the
#   replay of a record over a world and the robot model, and the solve request (world goals
#   and settings as the loop's options), and the export of a record as ROS 2 messages.
# ts::tamp is both.
ts_add_module(tamp_core
  SOURCES symbolic_state.cpp inference.cpp events.cpp execution_record.cpp execution_metrics.cpp
          task_planner.cpp pddl_planner.cpp loop.cpp
  DEPS ts::core ts::pddl)
ts_add_module(tamp_geometry
  SOURCES geometric_backend.cpp reach_limits.cpp replay.cpp solve_request.cpp ros_export.cpp
          world_robot.cpp
  DEPS ts::tamp_core ts::world ts::collision ts::robot ts::ik ts::motion ts::nav)
add_library(ts_tamp INTERFACE)
add_library(ts::tamp ALIAS ts_tamp)
target_link_libraries(ts_tamp INTERFACE ts::tamp_core ts::tamp_geometry)
