# SPDX-License-Identifier: Apache-2.0
add_executable(tamp-studio main.cpp)
target_link_libraries(tamp-studio PRIVATE ts::widgets)
install(TARGETS tamp-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
