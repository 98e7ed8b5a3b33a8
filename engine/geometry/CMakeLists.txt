# SPDX-License-Identifier: Apache-2.0
ts_add_module(geometry
  SOURCES shape.cpp mesh_import.cpp mesh_readers.cpp
  DEPS ts::core Eigen3::Eigen
  PRIVATE_DEPS assimp::assimp)
