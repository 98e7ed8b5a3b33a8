# SPDX-License-Identifier: Apache-2.0
# Renderer (OpenGL 3.3 core through a caller's function loader), the OSMesa off-screen
# context, and the one builder of draw data from the world and robot (scene_draw).
ts_add_module(render
  SOURCES bitmap_font.cpp camera.cpp demo_scene.cpp draw_data.cpp gl_functions.cpp image.cpp
          offscreen_context.cpp renderer.cpp scene_draw.cpp shaders.cpp tessellate.cpp
  DEPS ts::core Eigen3::Eigen ts::world ts::robot ts::geometry
  PRIVATE_DEPS ts::osmesa PNG::PNG)
