# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_tamp
  SOURCES test_json.cpp test_symbolic_state.cpp test_inference.cpp test_loop.cpp
          test_execution_record.cpp test_pddl_loop.cpp test_geometric.cpp test_pins.cpp
          test_support_chain.cpp
  DEPS ts::tamp)
