# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (preset `fuzz`, clang). Each module adds its own in <module>.cmake with
# ts_add_fuzzer(); CI runs each for a bounded time over its corpus folder, and every crash
# found is kept as a regression input under tests/fuzz/regressions/<target>/ (replayed by
# the normal test suite through the module's own regression test).
function(ts_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ts::options ${F_DEPS})
endfunction()
foreach(part pddl world robot)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake")
    include("${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake")
  endif()
endforeach()
