# SPDX-License-Identifier: Apache-2.0
# The task-and-motion loop: symbolic state, inference, the loop, execution records, and the
# geometric backend (when the world/robot/ik/motion modules exist).
set(TS_TAMP_SOURCES
  symbolic_state.cpp
  inference.cpp
  events.cpp
  execution_record.cpp
  task_planner.cpp
  loop.cpp)
set(TS_TAMP_DEPS ts::core ts::pddl ts::world ts::collision ts::robot ts::ik ts::motion ts::nav)
list(APPEND TS_TAMP_SOURCES pddl_planner.cpp geometric_backend.cpp)
ts_add_module(tamp SOURCES ${TS_TAMP_SOURCES} DEPS ${TS_TAMP_DEPS})
target_compile_definitions(ts_tamp PUBLIC TS_TAMP_HAVE_PDDL_PLANNER=1 TS_TAMP_HAVE_GEOMETRY=1)
