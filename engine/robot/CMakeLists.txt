# SPDX-License-Identifier: Apache-2.0
ts_add_module(robot
  SOURCES urdf.cpp package_path.cpp srdf.cpp robot_files.cpp robot_model.cpp tiago.cpp
  DEPS ts::core ts::geometry Eigen3::Eigen
  PRIVATE_DEPS tinyxml2::tinyxml2 ts::urdfdom)
