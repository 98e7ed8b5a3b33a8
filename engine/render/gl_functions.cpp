// SPDX-License-Identifier: Apache-2.0
#include "render/gl_functions.h"

#include <cstdio>
#include <string>

namespace ts::render {

core::Result<GlFunctions> loadGlFunctions(GlLoader loader) {
    if (loader == nullptr) return core::fail(core::badInput("no OpenGL function loader given"));
    GlFunctions gl;
#define TS_GL_LOAD(type, name)                                                                     \
    gl.name = reinterpret_cast<type>(loader("gl" #name));                                          \
    if (gl.name == nullptr)                                                                        \
        return core::fail(core::internalError("OpenGL function gl" #name " is not available"));
    TS_GL_FUNCTIONS(TS_GL_LOAD)
#undef TS_GL_LOAD
    GLint major = 0;
    GLint minor = 0;
    gl.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl.GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major < 3 || (major == 3 && minor < 3)) {
        const auto* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
        return core::fail(
            core::internalError("the renderer needs OpenGL 3.3 core; the context offers " +
                                std::string(version != nullptr ? version : "an unknown version")));
    }
    return gl;
}

} // namespace ts::render
