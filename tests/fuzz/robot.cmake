# SPDX-License-Identifier: Apache-2.0
ts_add_fuzzer(fuzz_urdf SOURCES fuzz_urdf.cpp DEPS ts::robot)
ts_add_fuzzer(fuzz_srdf SOURCES fuzz_srdf.cpp DEPS ts::robot)
target_compile_definitions(fuzz_srdf PRIVATE TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
