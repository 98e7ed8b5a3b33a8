# SPDX-License-Identifier: Apache-2.0
# One folder per engine module, plus cli (exit-code contract), gui (QtTest) and fuzz.
foreach(dir core pddl geometry world collision robot ik motion nav tamp render cli)
  add_subdirectory(${dir})
endforeach()
if(TS_BUILD_GUI)
  add_subdirectory(gui)
endif()
if(TS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
