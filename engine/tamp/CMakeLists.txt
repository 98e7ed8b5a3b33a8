# SPDX-License-Identifier: Apache-2.0
# The task-and-motion loop: symbolic state, inference, the loop, execution records, and the
# geometric backend (when the world/robot/ik/motion modules exist).
set(TS_TAMP_SOURCES
  json.cpp
  symbolic_state.cpp
  inference.cpp
  events.cpp
  execution_record.cpp
  task_planner.cpp
  loop.cpp)
set(TS_TAMP_DEPS ts::core)
set(TS_TAMP_DEFS)
set(_pddl "${PROJECT_SOURCE_DIR}/engine/pddl")
if(TARGET ts_pddl AND EXISTS "${_pddl}/grounder.h" AND EXISTS "${_pddl}/search.cpp")
  list(APPEND TS_TAMP_SOURCES pddl_planner.cpp)
  list(APPEND TS_TAMP_DEPS ts::pddl)
  list(APPEND TS_TAMP_DEFS TS_TAMP_HAVE_PDDL_PLANNER=1)
endif()
# The geometric executors need every motion-side module.
set(_geo_ok TRUE)
foreach(m world collision robot ik motion nav)
  if(NOT TARGET ts_${m})
    set(_geo_ok FALSE)
  endif()
endforeach()
if(_geo_ok)
  list(APPEND TS_TAMP_SOURCES geometric_backend.cpp)
  list(APPEND TS_TAMP_DEPS ts::world ts::collision ts::robot ts::ik ts::motion ts::nav)
  list(APPEND TS_TAMP_DEFS TS_TAMP_HAVE_GEOMETRY=1)
endif()
ts_add_module(tamp SOURCES ${TS_TAMP_SOURCES} DEPS ${TS_TAMP_DEPS})
if(TS_TAMP_DEFS)
  target_compile_definitions(ts_tamp PUBLIC ${TS_TAMP_DEFS})
endif()
