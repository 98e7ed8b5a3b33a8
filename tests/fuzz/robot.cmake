# SPDX-License-Identifier: Apache-2.0
ts_add_fuzzer(fuzz_urdf SOURCES fuzz_urdf.cpp DEPS ts::robot)
