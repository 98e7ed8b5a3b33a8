# SPDX-License-Identifier: Apache-2.0
ts_add_gtest(test_geometry
  SOURCES test_pose_shape.cpp test_mesh_import.cpp
  DEPS ts::geometry
  TIMEOUT 120) # a FIFO mesh or buffer that blocks fails here instead of hanging
