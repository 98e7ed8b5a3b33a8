# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_cli SOURCES test_cli.cpp DEPS ts::core)
target_compile_definitions(test_cli PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>"
                                           TS_ENGINE_EXE="$<TARGET_FILE:tamp-engine>")
add_dependencies(test_cli tamp)

# The option table of every subcommand, bad options and values, and the --json outputs.
ts_add_gtest(test_cli_options SOURCES test_cli_options.cpp DEPS ts::core)
target_compile_definitions(test_cli_options PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
add_dependencies(test_cli_options tamp)

# Hostile input (issue 19): FIFOs, devices, /dev/full, early signals. A hang is a failure
# through the TIMEOUT, not a timed assertion.
ts_add_gtest(test_cli_hostile SOURCES test_cli_hostile.cpp DEPS ts::core TIMEOUT 300)
target_compile_definitions(test_cli_hostile PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
add_dependencies(test_cli_hostile tamp)

# Issue 17: execution metrics of `tamp solve`, and a sharded `tamp bench tamp` sweep through
# GNU parallel (scripts/setup-deps installs it) put together by `tamp bench merge`.
ts_add_gtest(test_cli_bench SOURCES test_cli_bench.cpp DEPS ts::core TIMEOUT 900)
target_compile_definitions(test_cli_bench PRIVATE TS_TAMP_EXE="$<TARGET_FILE:tamp>")
add_dependencies(test_cli_bench tamp)
