# SPDX-License-Identifier: Apache-2.0
# PDDL front end (lexer, parser, writer, normaliser, grounder, validator, plan files) and the
# searches over the ground task.
set(TS_PDDL_SOURCES
  lexer.cpp
  diagnostics.cpp
  ast.cpp
  parser.cpp
  writer.cpp
  normalise.cpp
  grounder.cpp
  validator.cpp
  plan_io.cpp
  axioms.cpp
  search.cpp
  search_space.cpp
  state_registry.cpp
  heuristics.cpp
  split_disjunctions.cpp
  landmarks.cpp
  lazy_search.cpp
  anytime_search.cpp)
ts_add_module(pddl SOURCES ${TS_PDDL_SOURCES} DEPS ts::core)
