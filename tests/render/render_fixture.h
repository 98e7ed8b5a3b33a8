// SPDX-License-Identifier: Apache-2.0
#pragma once

// An off-screen context and renderer shared by the render tests of one process.

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "render/offscreen_context.h"
#include "render/renderer.h"

namespace ts::render::testing {

struct OffscreenRenderer {
    std::unique_ptr<OffscreenContext> context;
    std::unique_ptr<Renderer> renderer;

    /// The process-wide instance; nullptr (with the reason in `why`) when no GL is available.
    static OffscreenRenderer* instance(std::string* why = nullptr) {
        static std::string reason;
        static std::unique_ptr<OffscreenRenderer> shared = [] {
            auto r = std::make_unique<OffscreenRenderer>();
            auto ctx = OffscreenContext::create(64, 64);
            if (!ctx) {
                reason = ctx.error().format();
                return std::unique_ptr<OffscreenRenderer>();
            }
            r->context = std::move(*ctx);
            auto ren = Renderer::create(OffscreenContext::loader());
            if (!ren) {
                reason = ren.error().format();
                return std::unique_ptr<OffscreenRenderer>();
            }
            r->renderer = std::move(*ren);
            return r;
        }();
        if (why != nullptr) *why = reason;
        return shared.get();
    }

    Image render(const DrawData& data, int width, int height) {
        EXPECT_TRUE(context->resize(width, height).has_value());
        renderer->render(data, RenderTarget{width, height, 0});
        return context->readImage();
    }
};

/// True when the developer asked to run without GL on purpose (TS_ALLOW_NO_GL=1). Otherwise a
/// missing off-screen context fails the render tests: a broken OSMesa set-up must not pass.
[[nodiscard]] inline bool noGlAllowed() {
    const char* env = std::getenv("TS_ALLOW_NO_GL");
    return env != nullptr && std::string(env) == "1";
}

} // namespace ts::render::testing

/// Declares `var`, the shared OffscreenRenderer*; without GL the test fails (or skips, when
/// TS_ALLOW_NO_GL=1 asks for it).
#define TS_REQUIRE_GL(var)                                                                         \
    std::string var##_why;                                                                         \
    ::ts::render::testing::OffscreenRenderer* var =                                                \
        ::ts::render::testing::OffscreenRenderer::instance(&var##_why);                            \
    if (var == nullptr) {                                                                          \
        if (::ts::render::testing::noGlAllowed())                                                  \
            GTEST_SKIP() << "no off-screen OpenGL (skipped: TS_ALLOW_NO_GL=1): " << var##_why;     \
        FAIL() << "no off-screen OpenGL: " << var##_why                                            \
               << " (set TS_ALLOW_NO_GL=1 to skip the render tests on purpose)";                   \
    }                                                                                              \
    static_assert(true)
