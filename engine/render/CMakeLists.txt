# SPDX-License-Identifier: Apache-2.0
# Renderer (OpenGL 3.3 core through a caller's function loader) and the OSMesa off-screen
# context. The scene/robot builders are added when the world and robot modules exist.
set(TS_RENDER_SOURCES
  bitmap_font.cpp camera.cpp draw_data.cpp gl_functions.cpp image.cpp offscreen_context.cpp
  demo_scene.cpp renderer.cpp shaders.cpp tessellate.cpp)
ts_add_module(render
  SOURCES ${TS_RENDER_SOURCES}
  DEPS ts::core Eigen3::Eigen
  PRIVATE_DEPS ts::osmesa PNG::PNG)
