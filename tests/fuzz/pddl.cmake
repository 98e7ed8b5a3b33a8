# SPDX-License-Identifier: Apache-2.0
# libFuzzer target for the PDDL front end. Corpus seeds: tests/pddl/data; crash inputs kept
# in tests/fuzz/regressions/fuzz_pddl/ are replayed by test_pddl_front.
if(TARGET ts_pddl)
  ts_add_fuzzer(fuzz_pddl SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_pddl.cpp" DEPS ts::pddl)
endif()
