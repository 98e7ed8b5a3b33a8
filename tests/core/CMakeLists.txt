# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_core
  SOURCES test_rng.cpp test_error.cpp test_text_file.cpp test_xml_syntax.cpp test_json.cpp
  DEPS ts::core
  TIMEOUT 60) # a FIFO or /dev/zero read that hangs fails here instead of waiting forever
