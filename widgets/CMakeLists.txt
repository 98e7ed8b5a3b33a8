# SPDX-License-Identifier: Apache-2.0
set(CMAKE_AUTOMOC ON)
add_library(ts_widgets STATIC
  autosave.cpp autosave.h
  commands.cpp commands.h
  document.cpp document.h
  exports.cpp exports.h
  goals_panel.cpp goals_panel.h
  main_window.cpp main_window.h
  planning.cpp planning.h
  planning_panel.cpp planning_panel.h
  properties_panel.cpp properties_panel.h
  recent_files.cpp recent_files.h
  scene_tree.cpp scene_tree.h
  viewport.cpp viewport.h
  world_draw.cpp world_draw.h)
add_library(ts::widgets ALIAS ts_widgets)
target_include_directories(ts_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ts_widgets PUBLIC ts::options ts::core ts::geometry ts::world ts::render ts::robot ts::tamp
                                        Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)
