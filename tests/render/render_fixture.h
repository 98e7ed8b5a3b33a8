// SPDX-License-Identifier: Apache-2.0
#pragma once

// An off-screen context and renderer shared by the render tests of one process.

#include <gtest/gtest.h>

#include <memory>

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

} // namespace ts::render::testing
