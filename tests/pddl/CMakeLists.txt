# SPDX-License-Identifier: Apache-2.0
# PDDL front end: parser, writer, grounder, validator, plan files, fuzz regressions.
ts_add_gtest(test_pddl_front
  SOURCES test_parser.cpp test_writer.cpp test_grounder.cpp test_validator.cpp
          test_fuzz_regressions.cpp
  DEPS ts::pddl)
target_compile_definitions(test_pddl_front PRIVATE
  TS_PDDL_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions/fuzz_pddl")

# Optional: the shared benchmark suite (parse, ground, plan, validate), when present.
ts_add_gtest(test_pddl_benchmarks SOURCES test_benchmarks.cpp DEPS ts::pddl LABELS benchmarks)

# `tamp plan` / `tamp validate`: outputs and exit codes of the real executable.
if(TARGET tamp)
  ts_add_gtest(test_plan_cli SOURCES test_plan_cli.cpp DEPS ts::core)
  target_compile_definitions(test_plan_cli PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
  add_dependencies(test_plan_cli tamp)
endif()

# Searches and heuristics on hand-built ground tasks (the planner contract test).
ts_add_gtest(test_pddl_search SOURCES test_search.cpp test_heuristics.cpp test_search_space.cpp
  DEPS ts::pddl)

# Landmarks and the LAMA-style lazy search (the FF-style fallback).
ts_add_gtest(test_pddl_landmarks SOURCES test_landmarks.cpp test_lazy_search.cpp DEPS ts::pddl)

# The ADL fragment FF and Fast Downward accept, construct by construct, and derived
# predicates, solved end to end and validated.
ts_add_gtest(test_pddl_compat SOURCES test_compat.cpp test_derived.cpp DEPS ts::pddl)

# The anytime loop: restarting weighted A* under the best cost (anytime_search.h).
ts_add_gtest(test_pddl_anytime SOURCES test_anytime.cpp DEPS ts::pddl)
