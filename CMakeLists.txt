# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(tamp-studio VERSION 0.1.0 DESCRIPTION "Task-and-motion planning studio for the TIAGo"
        HOMEPAGE_URL "https://example.invalid/tamp-studio" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TS_BUILD_GUI "Build the Qt GUI (tamp-studio) and its tests" ON)
option(TS_BUILD_TESTS "Build the test suite" ON)
option(TS_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
option(TS_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(TS_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(TS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TsCompilerOptions)
include(TsDependencies)
include(GNUInstallDirs)

set(TS_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(TS_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Shared folder with benchmark PDDL suites (read at test time, never copied)")

add_subdirectory(engine)
if(TS_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(TS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(packaging)
