# SPDX-License-Identifier: Apache-2.0
add_subdirectory(cli)
if(TS_BUILD_GUI)
  add_subdirectory(studio)
endif()
