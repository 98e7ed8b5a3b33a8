// SPDX-License-Identifier: Apache-2.0
#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <cstring>
#include <string>

namespace ts::render {
namespace {

constexpr int kMaxSize = 16384;

void* osmesaProc(const char* name) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

} // namespace

core::Result<std::unique_ptr<OffscreenContext>> OffscreenContext::create(int width, int height) {
    if (width <= 0 || height <= 0 || width > kMaxSize || height > kMaxSize)
        return core::fail(core::badInput("off-screen image size " + std::to_string(width) + "x" +
                                         std::to_string(height) + " is out of range (1.." +
                                         std::to_string(kMaxSize) + ")"));
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           8,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (ctx == nullptr)
        return core::fail(core::internalError(
            "OSMesa could not create an OpenGL 3.3 core context (is Mesa's llvmpipe present?)"));
    std::unique_ptr<OffscreenContext> result(new OffscreenContext());
    result->context_ = ctx;
    if (auto st = result->resize(width, height); !st) return core::fail(st.error());
    return result;
}

OffscreenContext::~OffscreenContext() {
    if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

core::Status OffscreenContext::resize(int width, int height) {
    if (width <= 0 || height <= 0 || width > kMaxSize || height > kMaxSize)
        return core::fail(core::badInput("off-screen image size " + std::to_string(width) + "x" +
                                         std::to_string(height) + " is out of range"));
    width_ = width;
    height_ = height;
    buffer_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    return makeCurrent();
}

core::Status OffscreenContext::makeCurrent() {
    if (OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                          width_, height_) != GL_TRUE)
        return core::fail(core::internalError("OSMesaMakeCurrent failed"));
    return {};
}

GlLoader OffscreenContext::loader() {
    return &osmesaProc;
}

Image OffscreenContext::readImage() const {
    glFinish();
    // OSMesa's buffer is bottom-row first (OSMESA_Y_UP); images are top-row first.
    Image image(width_, height_);
    const std::size_t row = std::size_t(width_) * 4;
    for (int y = 0; y < height_; ++y)
        std::memcpy(image.pixels.data() + std::size_t(y) * row,
                    buffer_.data() + std::size_t(height_ - 1 - y) * row, row);
    return image;
}

std::string OffscreenContext::description() const {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer != nullptr ? renderer : "?") + " / " +
           (version != nullptr ? version : "?");
}

} // namespace ts::render
