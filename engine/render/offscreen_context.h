// SPDX-License-Identifier: Apache-2.0
#pragma once

// An off-screen OpenGL core context (OSMesa, llvmpipe): no display, no window system.

#include <memory>
#include <vector>

#include "core/result.h"
#include "render/gl_functions.h"
#include "render/image.h"

namespace ts::render {

class OffscreenContext {
public:
    /// Creates a GL 3.3+ core context with a width x height RGBA colour buffer and makes it
    /// current on the calling thread. One context per thread at a time.
    [[nodiscard]] static core::Result<std::unique_ptr<OffscreenContext>> create(int width,
                                                                                int height);
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    /// Resizes the default framebuffer (keeps the context and its GL objects).
    [[nodiscard]] core::Status resize(int width, int height);
    [[nodiscard]] core::Status makeCurrent();

    [[nodiscard]] int width() const { return width_; }
    [[nodiscard]] int height() const { return height_; }

    /// OSMesaGetProcAddress, in the shape the renderer's loader takes.
    [[nodiscard]] static GlLoader loader();

    /// Reads the default framebuffer (after glFinish) as a top-row-first RGBA image.
    [[nodiscard]] Image readImage() const;

    /// "renderer / version" strings of the current context, e.g. "llvmpipe ... / 4.5 ...".
    [[nodiscard]] std::string description() const;

private:
    OffscreenContext() = default;
    void* context_ = nullptr; // OSMesaContext, kept opaque so osmesa.h stays private
    std::vector<unsigned char> buffer_;
    int width_ = 0;
    int height_ = 0;
};

} // namespace ts::render
