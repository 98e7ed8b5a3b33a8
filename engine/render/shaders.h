// SPDX-License-Identifier: Apache-2.0
#pragma once

// GLSL 3.30 core sources of the renderer's programs, embedded so the renderer needs no
// data files at run time.

namespace ts::render::shaders {

extern const char* const kLitVertex;
extern const char* const kLitFragment;
extern const char* const kDepthVertex;
extern const char* const kDepthFragment;
extern const char* const kIdFragment;
extern const char* const kFlatFragment;
extern const char* const kFullscreenVertex;
extern const char* const kBackgroundFragment;
extern const char* const kOutlineFragment;
extern const char* const kLineVertex;
extern const char* const kLineFragment;
extern const char* const kPointVertex;
extern const char* const kPointFragment;
extern const char* const kTextVertex;
extern const char* const kTextFragment;

} // namespace ts::render::shaders
