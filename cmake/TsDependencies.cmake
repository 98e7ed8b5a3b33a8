# SPDX-License-Identifier: Apache-2.0
# Every third-party dependency is found here, once. Modules link the imported targets:
#   Eigen3::Eigen, ts::bullet, ompl::ompl, ts::nlopt, assimp::assimp, tinyxml2::tinyxml2,
#   ts::urdfdom,
#   ts::osmesa, PNG::PNG, CLI11::CLI11, nlohmann_json::nlohmann_json, GTest::gtest,
#   benchmark::benchmark, yaml-cpp (tests only), Qt6::*.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)
# URDF parsing (Debian liburdfdom-dev 3.0, with console_bridge and TinyXML 1): private to
# engine/robot, which turns urdf::Model into its own types.
find_package(urdfdom REQUIRED CONFIG)
add_library(ts_urdfdom INTERFACE)
add_library(ts::urdfdom ALIAS ts_urdfdom)
target_link_libraries(ts_urdfdom INTERFACE urdfdom::urdfdom_model console_bridge::console_bridge)
# Header-only (Debian libcli11-dev, nlohmann-json3-dev): build dependencies only.
find_package(CLI11 REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)

# Bullet: Debian ships a float and a float64 build. We use float64 everywhere (signed
# distances feed the IK's gradients); bullet-float64.pc adds -DBT_USE_DOUBLE_PRECISION.
pkg_check_modules(TS_BULLET REQUIRED IMPORTED_TARGET bullet-float64)
add_library(ts_bullet INTERFACE)
add_library(ts::bullet ALIAS ts_bullet)
target_link_libraries(ts_bullet INTERFACE PkgConfig::TS_BULLET)

pkg_check_modules(TS_NLOPT REQUIRED IMPORTED_TARGET nlopt)
add_library(ts_nlopt INTERFACE)
add_library(ts::nlopt ALIAS ts_nlopt)
target_link_libraries(ts_nlopt INTERFACE PkgConfig::TS_NLOPT)

# OMPL's config needs Boost serialization/filesystem/system (Debian: libboost-*-dev).
find_package(ompl REQUIRED)
add_library(ts_ompl INTERFACE)
add_library(ts::ompl ALIAS ts_ompl)
target_include_directories(ts_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ts_ompl INTERFACE ${OMPL_LIBRARIES})

pkg_check_modules(TS_OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(ts_osmesa INTERFACE)
add_library(ts::osmesa ALIAS ts_osmesa)
target_link_libraries(ts_osmesa INTERFACE PkgConfig::TS_OSMESA)

if(TS_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Debian libyaml-cpp-dev: the ROS export's test reads every file it writes with a real YAML
  # parser. The export itself writes its YAML by hand (no runtime dependency).
  find_package(yaml-cpp REQUIRED CONFIG)
endif()
if(TS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
if(TS_BUILD_GUI)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
endif()
