# SPDX-License-Identifier: Apache-2.0
# QtTest GUI tests; ctest runs them on the offscreen platform.
set(CMAKE_AUTOMOC ON)
function(ts_add_qttest name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ts::options ts::widgets Qt6::Test ${T_DEPS})
  target_compile_definitions(${name} PRIVATE TS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TS_STUDIO_EXE="$<TARGET_FILE:tamp-studio>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS gui)
endfunction()
ts_add_qttest(test_main_window SOURCES test_main_window.cpp)
add_dependencies(test_main_window tamp-studio)
ts_add_qttest(test_editor SOURCES test_editor.cpp)
set_tests_properties(test_editor PROPERTIES TIMEOUT 180)
ts_add_qttest(test_editor_usability SOURCES test_editor_usability.cpp)
set_tests_properties(test_editor_usability PROPERTIES TIMEOUT 300)
