# SPDX-License-Identifier: Apache-2.0
# Engine modules in dependency order (see DESIGN.md). Each module's CMakeLists.txt calls
# ts_add_module() with its sources and dependencies.
set(TS_ENGINE_MODULES core pddl geometry world collision robot ik motion nav tamp render)
foreach(module IN LISTS TS_ENGINE_MODULES)
  add_subdirectory(${module})
endforeach()
