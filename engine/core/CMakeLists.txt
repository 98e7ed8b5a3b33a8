# SPDX-License-Identifier: Apache-2.0
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h" @ONLY)
ts_add_module(core
  SOURCES error.cpp json.cpp log.cpp parse.cpp paths.cpp rng.cpp text_file.cpp xml_syntax.cpp
  DEPS Threads::Threads nlohmann_json::nlohmann_json)
target_include_directories(ts_core PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/generated")
# Developer builds find assets/ and worlds/ in the source tree (see paths.h).
set_source_files_properties(paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "TS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
