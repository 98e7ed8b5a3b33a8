# SPDX-License-Identifier: Apache-2.0
set(CMAKE_AUTOMOC ON)
add_library(ts_widgets STATIC
  main_window.cpp main_window.h)
add_library(ts::widgets ALIAS ts_widgets)
target_include_directories(ts_widgets PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(ts_widgets PUBLIC ts::options ts::core Qt6::Widgets Qt6::OpenGLWidgets)
foreach(module world robot tamp render)
  if(TARGET ts_${module})
    target_link_libraries(ts_widgets PUBLIC ts::${module})
  endif()
endforeach()
