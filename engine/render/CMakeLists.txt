# SPDX-License-Identifier: Apache-2.0
# Renderer (OpenGL 3.3 core through a caller's function loader) and the OSMesa off-screen
# context. The scene and robot builders (scene_draw) are part of it when the world and robot
# modules are in the build.
set(TS_RENDER_SOURCES
  bitmap_font.cpp camera.cpp demo_scene.cpp draw_data.cpp gl_functions.cpp image.cpp
  offscreen_context.cpp renderer.cpp shaders.cpp tessellate.cpp)
list(APPEND TS_RENDER_SOURCES scene_draw.cpp)
set(TS_RENDER_DEPS ts::core Eigen3::Eigen ts::world ts::robot ts::geometry)
ts_add_module(render
  SOURCES ${TS_RENDER_SOURCES}
  DEPS ${TS_RENDER_DEPS}
  PRIVATE_DEPS ts::osmesa PNG::PNG)
target_compile_definitions(ts_render PUBLIC TS_RENDER_HAS_SCENE=1)
