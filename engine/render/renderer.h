// SPDX-License-Identifier: Apache-2.0
#pragma once

// The OpenGL 3.3 core renderer: draws a DrawData into a framebuffer, and picks by an id
// buffer. Qt-free: it is given a function loader, so the same code runs in the GUI's
// QOpenGLWidget and in an OSMesa context.
//
// Thread safety: a Renderer belongs to one GL context; every call (including the destructor)
// must happen with that context current.

#include <cstdint>
#include <memory>
#include <optional>

#include <Eigen/Core>

#include "core/result.h"
#include "render/draw_data.h"
#include "render/gl_functions.h"

namespace ts::render {

struct RenderOptions {
    int samples = 4;          ///< multisampling (1 = off)
    int shadowMapSize = 2048; ///< texels per side of the directional light's shadow map
    float pixelScale = 0.0f;  ///< line, outline and text scale; 0: image height / 720
};

/// Where to draw: a framebuffer object (0 = the context's default one, or the FBO a
/// QOpenGLWidget exposes through defaultFramebufferObject()) of width x height pixels.
struct RenderTarget {
    int width = 0;
    int height = 0;
    std::uint32_t framebuffer = 0;
};

struct PickHit {
    std::uint32_t entityId = 0; ///< 0 when the floor was hit
    bool floor = false;
    Eigen::Vector3d point = Eigen::Vector3d::Zero(); ///< world point under the pixel (m)
};

struct RenderStats {
    int drawCalls = 0;
    std::size_t triangles = 0;
    std::size_t cachedMeshes = 0;
};

class Renderer {
public:
    /// Loads the GL entry points, compiles the shaders and creates the fixed GL objects.
    [[nodiscard]] static core::Result<std::unique_ptr<Renderer>> create(GlLoader loader,
                                                                        RenderOptions options = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Draws one frame. Leaves the target framebuffer bound.
    void render(const DrawData& data, const RenderTarget& target);

    /// What lies under pixel (x, y) (top-left origin) of a width x height view of the data:
    /// an entity with an id, the floor, or nothing (background, or items flagged kNoPick).
    [[nodiscard]] std::optional<PickHit> pick(const DrawData& data, int width, int height, int x,
                                              int y);

    [[nodiscard]] const RenderOptions& options() const { return options_; }
    void setOptions(const RenderOptions& options);
    [[nodiscard]] const RenderStats& lastStats() const { return stats_; }

    /// Frees the GPU copies of meshes no draw data has used for `frames` frames.
    void evictUnusedMeshes(int frames = 120);

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl, RenderOptions options);
    std::unique_ptr<Impl> impl_;
    RenderOptions options_;
    RenderStats stats_;
};

/// The id drawn for the floor in the pick buffer (never an entity's).
inline constexpr std::uint32_t kFloorPickId = 0xFFFFFFFFu;

} // namespace ts::render
