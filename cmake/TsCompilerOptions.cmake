# SPDX-License-Identifier: Apache-2.0
# Warnings, sanitizers and ccache: one interface target every project target links.
add_library(ts_options INTERFACE)
add_library(ts::options ALIAS ts_options)
target_compile_options(ts_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(TS_WARNINGS_AS_ERRORS)
  target_compile_options(ts_options INTERFACE -Werror)
endif()
if(TS_SANITIZE)
  target_compile_options(ts_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                              -fno-sanitize-recover=undefined)
  target_link_options(ts_options INTERFACE -fsanitize=address,undefined)
endif()

find_program(TS_CCACHE ccache)
if(TS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${TS_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${TS_CCACHE}")
endif()

# ts_add_module(NAME SOURCES ... DEPS ... PRIVATE_DEPS ...)
# One static library per engine module: ts_<name>, alias ts::<name>.
function(ts_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(ts_${name} STATIC ${M_SOURCES})
  add_library(ts::${name} ALIAS ts_${name})
  target_include_directories(ts_${name} PUBLIC "${PROJECT_SOURCE_DIR}/engine")
  target_link_libraries(ts_${name} PUBLIC ts::options ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
endfunction()

# ts_add_gtest(NAME SOURCES ... DEPS ... [LABELS ...])
function(ts_add_gtest name)
  # TIMEOUT: seconds after which ctest stops each test of the binary (a hang is a failure,
  # not a wait); default: ctest's own.
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ts::options ${T_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TS_SHARED_DIR="${TS_SHARED_DIR}")
  if(T_TIMEOUT)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()
