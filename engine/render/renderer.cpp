// SPDX-License-Identifier: Apache-2.0
#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/bitmap_font.h"
#include "render/shaders.h"
#include "render/tessellate.h"

namespace ts::render {
namespace {

using Mat4f = Eigen::Matrix4f;
using Mat3f = Eigen::Matrix3f;
using Vec3f = Eigen::Vector3f;

constexpr float kFloorZ = -0.0005f;
constexpr int kFontColumns = 16;
constexpr int kFontRows = 6;
constexpr int kFontCellW = 6;
constexpr int kFontCellH = 8;
constexpr int kSolidGlyph = kGlyphCount; // an extra all-set cell for label backgrounds

struct GpuMesh {
    GLuint vao = 0;
    GLuint vbo = 0;
    GLuint ibo = 0;
    GLsizei count = 0;
};

struct CachedMesh {
    GpuMesh gpu;
    std::shared_ptr<const MeshData> keep; // pins the key's address while cached
    std::uint64_t lastFrame = 0;
};

struct Program {
    GLuint id = 0;
    std::unordered_map<std::string, GLint> locations;
};

float srgbToLinear(float c) {
    return std::pow(std::clamp(c, 0.0f, 1.0f), 2.2f);
}

Eigen::Vector4f linear(const Rgba& c) {
    return {srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b), c.a};
}

Mat4f orthographic(float l, float r, float b, float t, float n, float f) {
    Mat4f m = Mat4f::Identity();
    m(0, 0) = 2.0f / (r - l);
    m(1, 1) = 2.0f / (t - b);
    m(2, 2) = -2.0f / (f - n);
    m(0, 3) = -(r + l) / (r - l);
    m(1, 3) = -(t + b) / (t - b);
    m(2, 3) = -(f + n) / (f - n);
    return m;
}

Mat4f lookAt(const Vec3f& eye, const Vec3f& target, const Vec3f& upHint) {
    const Vec3f f = (target - eye).normalized();
    Vec3f up = upHint;
    if (std::abs(f.dot(up)) > 0.99f) up = Vec3f::UnitY();
    const Vec3f s = f.cross(up).normalized();
    const Vec3f u = s.cross(f);
    Mat4f m = Mat4f::Identity();
    m.block<1, 3>(0, 0) = s.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -s.dot(eye);
    m(1, 3) = -u.dot(eye);
    m(2, 3) = f.dot(eye);
    return m;
}

/// Rotation taking +z onto the unit vector d.
Eigen::Matrix3d rotationFromZ(const Eigen::Vector3d& d) {
    return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
}

bool isTranslucent(const DrawItem& item) {
    return (item.flags & (kGhost | kTransparent)) != 0 || item.color.a < 0.999f;
}

struct LineRange {
    GLint first = 0;
    GLsizei count = 0;
    Rgba color;
    float width = 1.0f;
    bool throughObjects = false;
};

struct PointRange {
    GLint first = 0;
    GLsizei count = 0;
    Rgba color;
    float size = 1.0f;
};

} // namespace

struct Renderer::Impl {
    GlFunctions gl;
    Program lit, depth, id, flat, background, outline, line, point, text;
    GpuMesh box, sphere, cylinder, cone, quad;
    std::map<std::pair<long, long>, CachedMesh> capsules;
    std::unordered_map<const MeshData*, CachedMesh> meshes;
    GLuint emptyVao = 0;
    GLuint lineVao = 0, lineVbo = 0;
    GLuint pointVao = 0, pointVbo = 0;
    GLuint textVao = 0, textVbo = 0;
    GLuint fontTexture = 0;
    // Frame (multisampled) buffer.
    GLuint frameFbo = 0, frameColor = 0, frameDepth = 0;
    int frameW = 0, frameH = 0, frameSamples = 0;
    // Selection mask.
    GLuint maskFbo = 0, maskTexture = 0;
    int maskW = 0, maskH = 0;
    // Shadow map.
    GLuint shadowFbo = 0, shadowTexture = 0;
    int shadowSize = 0;
    // Pick buffer.
    GLuint pickFbo = 0, pickColor = 0, pickDepth = 0;
    int pickW = 0, pickH = 0;
    int maxSamples = 1;
    std::uint64_t frame = 0;
    int drawCalls = 0;
    std::size_t triangles = 0;

    ~Impl() { release(); }

    void release() {
        if (gl.DeleteBuffers == nullptr) return;
        auto freeMesh = [this](GpuMesh& m) {
            if (m.vao != 0) gl.DeleteVertexArrays(1, &m.vao);
            if (m.vbo != 0) gl.DeleteBuffers(1, &m.vbo);
            if (m.ibo != 0) gl.DeleteBuffers(1, &m.ibo);
            m = {};
        };
        for (GpuMesh* m : {&box, &sphere, &cylinder, &cone, &quad})
            freeMesh(*m);
        for (auto& [key, c] : capsules)
            freeMesh(c.gpu);
        for (auto& [key, c] : meshes)
            freeMesh(c.gpu);
        capsules.clear();
        meshes.clear();
        for (Program* p : {&lit, &depth, &id, &flat, &background, &outline, &line, &point, &text})
            if (p->id != 0) gl.DeleteProgram(p->id);
        for (GLuint* v : {&emptyVao, &lineVao, &pointVao, &textVao})
            if (*v != 0) gl.DeleteVertexArrays(1, v);
        for (GLuint* b : {&lineVbo, &pointVbo, &textVbo})
            if (*b != 0) gl.DeleteBuffers(1, b);
        for (GLuint* t : {&fontTexture, &maskTexture, &shadowTexture})
            if (*t != 0) gl.DeleteTextures(1, t);
        for (GLuint* f : {&frameFbo, &maskFbo, &shadowFbo, &pickFbo})
            if (*f != 0) gl.DeleteFramebuffers(1, f);
        for (GLuint* r : {&frameColor, &frameDepth, &pickColor, &pickDepth})
            if (*r != 0) gl.DeleteRenderbuffers(1, r);
    }

    // ---- setup --------------------------------------------------------------------------

    core::Result<GLuint> compile(GLenum type, const char* source, const char* name) {
        const GLuint shader = gl.CreateShader(type);
        gl.ShaderSource(shader, 1, &source, nullptr);
        gl.CompileShader(shader);
        GLint ok = 0;
        gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (ok == GL_FALSE) {
            std::string log(4096, '\0');
            GLsizei length = 0;
            gl.GetShaderInfoLog(shader, GLsizei(log.size()), &length, log.data());
            log.resize(std::size_t(std::max(length, 0)));
            gl.DeleteShader(shader);
            return core::fail(
                core::internalError(std::string("shader ") + name + " does not compile: " + log));
        }
        return shader;
    }

    core::Status build(Program& program, const char* vertex, const char* fragment,
                       const char* name) {
        auto vs = compile(GL_VERTEX_SHADER, vertex, name);
        if (!vs) return core::fail(vs.error());
        auto fs = compile(GL_FRAGMENT_SHADER, fragment, name);
        if (!fs) {
            gl.DeleteShader(*vs);
            return core::fail(fs.error());
        }
        program.id = gl.CreateProgram();
        gl.AttachShader(program.id, *vs);
        gl.AttachShader(program.id, *fs);
        gl.LinkProgram(program.id);
        gl.DeleteShader(*vs);
        gl.DeleteShader(*fs);
        GLint ok = 0;
        gl.GetProgramiv(program.id, GL_LINK_STATUS, &ok);
        if (ok == GL_FALSE) {
            std::string log(4096, '\0');
            GLsizei length = 0;
            gl.GetProgramInfoLog(program.id, GLsizei(log.size()), &length, log.data());
            log.resize(std::size_t(std::max(length, 0)));
            return core::fail(
                core::internalError(std::string("program ") + name + " does not link: " + log));
        }
        return {};
    }

    GLint loc(Program& p, const char* name) {
        auto it = p.locations.find(name);
        if (it != p.locations.end()) return it->second;
        const GLint l = gl.GetUniformLocation(p.id, name);
        p.locations.emplace(name, l);
        return l;
    }

    GpuMesh upload(const TriMesh& mesh) {
        GpuMesh m;
        gl.GenVertexArrays(1, &m.vao);
        gl.GenBuffers(1, &m.vbo);
        gl.GenBuffers(1, &m.ibo);
        gl.BindVertexArray(m.vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, m.vbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(float)),
                      mesh.vertices.data(), GL_STATIC_DRAW);
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                      GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                      GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(0);
        gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
        gl.EnableVertexAttribArray(1);
        gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                               reinterpret_cast<const void*>(3 * sizeof(float)));
        gl.BindVertexArray(0);
        m.count = GLsizei(mesh.indices.size());
        return m;
    }

    void makeStream(GLuint& vao, GLuint& vbo, std::initializer_list<std::pair<int, int>> attribs) {
        gl.GenVertexArrays(1, &vao);
        gl.GenBuffers(1, &vbo);
        gl.BindVertexArray(vao);
        gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
        int stride = 0;
        for (const auto& a : attribs)
            stride += a.second;
        int offset = 0;
        for (const auto& [index, size] : attribs) {
            gl.EnableVertexAttribArray(GLuint(index));
            gl.VertexAttribPointer(
                GLuint(index), size, GL_FLOAT, GL_FALSE, GLsizei(stride * int(sizeof(float))),
                reinterpret_cast<const void*>(std::size_t(offset) * sizeof(float)));
            offset += size;
        }
        gl.BindVertexArray(0);
    }

    void makeFont() {
        const int w = kFontColumns * kFontCellW;
        const int h = kFontRows * kFontCellH;
        std::vector<std::uint8_t> texels(std::size_t(w * h), 0);
        for (int g = 0; g <= kGlyphCount; ++g) {
            const int cx = (g % kFontColumns) * kFontCellW;
            const int cy = (g / kFontColumns) * kFontCellH;
            for (int row = 0; row < kFontCellH; ++row)
                for (int col = 0; col < kFontCellW; ++col) {
                    bool on = g == kSolidGlyph;
                    if (!on && row < kGlyphHeight && col < kGlyphWidth)
                        on = (glyph(char(32 + g))[std::size_t(row)] >> (4 - col)) & 1;
                    texels[std::size_t((cy + row) * w + cx + col)] = on ? 255 : 0;
                }
        }
        gl.GenTextures(1, &fontTexture);
        gl.BindTexture(GL_TEXTURE_2D, fontTexture);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, texels.data());
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }

    core::Status init() {
        if (auto st = build(lit, shaders::kLitVertex, shaders::kLitFragment, "lit"); !st) return st;
        if (auto st = build(depth, shaders::kDepthVertex, shaders::kDepthFragment, "depth"); !st)
            return st;
        if (auto st = build(id, shaders::kDepthVertex, shaders::kIdFragment, "id"); !st) return st;
        if (auto st = build(flat, shaders::kDepthVertex, shaders::kFlatFragment, "flat"); !st)
            return st;
        if (auto st = build(background, shaders::kFullscreenVertex, shaders::kBackgroundFragment,
                            "background");
            !st)
            return st;
        if (auto st =
                build(outline, shaders::kFullscreenVertex, shaders::kOutlineFragment, "outline");
            !st)
            return st;
        if (auto st = build(line, shaders::kLineVertex, shaders::kLineFragment, "line"); !st)
            return st;
        if (auto st = build(point, shaders::kPointVertex, shaders::kPointFragment, "point"); !st)
            return st;
        if (auto st = build(text, shaders::kTextVertex, shaders::kTextFragment, "text"); !st)
            return st;
        box = upload(unitBox());
        sphere = upload(unitSphere());
        cylinder = upload(unitCylinder());
        cone = upload(unitCone());
        TriMesh q;
        q.vertices = {-0.5f, -0.5f, 0, 0, 0, 1, 0.5f,  -0.5f, 0, 0, 0, 1,
                      0.5f,  0.5f,  0, 0, 0, 1, -0.5f, 0.5f,  0, 0, 0, 1};
        q.indices = {0, 1, 2, 0, 2, 3};
        quad = upload(q);
        gl.GenVertexArrays(1, &emptyVao);
        makeStream(lineVao, lineVbo, {{0, 3}, {1, 3}, {2, 1}});
        makeStream(pointVao, pointVbo, {{0, 3}});
        makeStream(textVao, textVbo, {{0, 2}, {1, 2}, {2, 4}});
        makeFont();
        gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
        const GLenum err = gl.GetError();
        if (err != GL_NO_ERROR)
            return core::fail(core::internalError("OpenGL error " + std::to_string(err) +
                                                  " while creating the renderer"));
        return {};
    }

    // ---- render targets -----------------------------------------------------------------

    void ensureFrame(int w, int h, int samples) {
        samples = std::clamp(samples, 1, std::max(maxSamples, 1));
        if (frameFbo != 0 && w == frameW && h == frameH && samples == frameSamples) return;
        if (frameFbo == 0) {
            gl.GenFramebuffers(1, &frameFbo);
            gl.GenRenderbuffers(1, &frameColor);
            gl.GenRenderbuffers(1, &frameDepth);
        }
        gl.BindRenderbuffer(GL_RENDERBUFFER, frameColor);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA8, w,
                                          h);
        gl.BindRenderbuffer(GL_RENDERBUFFER, frameDepth);
        gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0,
                                          GL_DEPTH24_STENCIL8, w, h);
        gl.BindFramebuffer(GL_FRAMEBUFFER, frameFbo);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                   frameColor);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                   frameDepth);
        frameW = w;
        frameH = h;
        frameSamples = samples;
    }

    void ensureMask(int w, int h) {
        if (maskFbo != 0 && w == maskW && h == maskH) return;
        if (maskFbo == 0) {
            gl.GenFramebuffers(1, &maskFbo);
            gl.GenTextures(1, &maskTexture);
        }
        gl.BindTexture(GL_TEXTURE_2D, maskTexture);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RG8, w, h, 0, GL_RG, GL_UNSIGNED_BYTE, nullptr);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.BindFramebuffer(GL_FRAMEBUFFER, maskFbo);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, maskTexture,
                                0);
        maskW = w;
        maskH = h;
    }

    void ensureShadow(int size) {
        if (shadowFbo != 0 && size == shadowSize) return;
        if (shadowFbo == 0) {
            gl.GenFramebuffers(1, &shadowFbo);
            gl.GenTextures(1, &shadowTexture);
        }
        gl.BindTexture(GL_TEXTURE_2D, shadowTexture);
        gl.TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT,
                      GL_UNSIGNED_INT, nullptr);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        gl.BindFramebuffer(GL_FRAMEBUFFER, shadowFbo);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture,
                                0);
        gl.DrawBuffer(GL_NONE);
        gl.ReadBuffer(GL_NONE);
        shadowSize = size;
    }

    void ensurePick(int w, int h) {
        if (pickFbo != 0 && w == pickW && h == pickH) return;
        if (pickFbo == 0) {
            gl.GenFramebuffers(1, &pickFbo);
            gl.GenRenderbuffers(1, &pickColor);
            gl.GenRenderbuffers(1, &pickDepth);
        }
        gl.BindRenderbuffer(GL_RENDERBUFFER, pickColor);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, w, h);
        gl.BindRenderbuffer(GL_RENDERBUFFER, pickDepth);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
        gl.BindFramebuffer(GL_FRAMEBUFFER, pickFbo);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                   pickColor);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, pickDepth);
        pickW = w;
        pickH = h;
    }

    // ---- meshes -------------------------------------------------------------------------

    /// The GPU mesh for a shape and the scale that maps its unit mesh to the shape's size.
    const GpuMesh* meshFor(const Shape& shape, Eigen::Vector3d& scale) {
        scale = shape.size;
        switch (shape.kind) {
        case ShapeKind::Box: return &box;
        case ShapeKind::Sphere: scale = Eigen::Vector3d::Constant(shape.size.x()); return &sphere;
        case ShapeKind::Cylinder:
            scale = {shape.size.x(), shape.size.x(), shape.size.z()};
            return &cylinder;
        case ShapeKind::Cone:
            scale = {shape.size.x(), shape.size.x(), shape.size.z()};
            return &cone;
        case ShapeKind::Capsule: {
            scale = Eigen::Vector3d::Ones();
            // Quantised to 0.1 mm so the same capsule is tessellated once.
            const std::pair<long, long> key{std::lround(shape.size.x() * 1e4),
                                            std::lround(shape.size.z() * 1e4)};
            auto it = capsules.find(key);
            if (it == capsules.end())
                it = capsules
                         .emplace(key, CachedMesh{upload(capsule(double(key.first) * 1e-4,
                                                                 double(key.second) * 1e-4)),
                                                  nullptr, frame})
                         .first;
            it->second.lastFrame = frame;
            return &it->second.gpu;
        }
        case ShapeKind::Mesh: {
            if (!shape.mesh) return nullptr;
            auto it = meshes.find(shape.mesh.get());
            if (it == meshes.end()) {
                const TriMesh tri = fromMeshData(*shape.mesh);
                if (tri.indices.empty()) return nullptr;
                it = meshes.emplace(shape.mesh.get(), CachedMesh{upload(tri), shape.mesh, frame})
                         .first;
            }
            it->second.lastFrame = frame;
            return &it->second.gpu;
        }
        }
        return nullptr;
    }

    void evict(int frames) {
        auto old = [&](const CachedMesh& c) { return frame > c.lastFrame + std::uint64_t(frames); };
        for (auto it = meshes.begin(); it != meshes.end();) {
            if (old(it->second)) {
                gl.DeleteVertexArrays(1, &it->second.gpu.vao);
                gl.DeleteBuffers(1, &it->second.gpu.vbo);
                gl.DeleteBuffers(1, &it->second.gpu.ibo);
                it = meshes.erase(it);
            } else {
                ++it;
            }
        }
        for (auto it = capsules.begin(); it != capsules.end();) {
            if (old(it->second)) {
                gl.DeleteVertexArrays(1, &it->second.gpu.vao);
                gl.DeleteBuffers(1, &it->second.gpu.vbo);
                gl.DeleteBuffers(1, &it->second.gpu.ibo);
                it = capsules.erase(it);
            } else {
                ++it;
            }
        }
    }

    void draw(const GpuMesh& mesh) {
        gl.BindVertexArray(mesh.vao);
        gl.DrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
        ++drawCalls;
        triangles += std::size_t(mesh.count / 3);
    }

    static Mat4f modelMatrix(const Eigen::Isometry3d& world_T_shape, const Eigen::Vector3d& scale) {
        Eigen::Matrix4d m = world_T_shape.matrix();
        m.block<3, 3>(0, 0) = m.block<3, 3>(0, 0) * scale.asDiagonal();
        return m.cast<float>();
    }

    static Mat3f normalMatrix(const Mat4f& model) {
        const Mat3f a = model.block<3, 3>(0, 0);
        const float det = a.determinant();
        if (std::abs(det) < 1e-20f) return Mat3f::Identity();
        return a.inverse().transpose();
    }

    void setMat4(Program& p, const char* name, const Mat4f& m) {
        gl.UniformMatrix4fv(loc(p, name), 1, GL_FALSE, m.data());
    }
    void setMat3(Program& p, const char* name, const Mat3f& m) {
        gl.UniformMatrix3fv(loc(p, name), 1, GL_FALSE, m.data());
    }
    void setVec4(Program& p, const char* name, const Eigen::Vector4f& v) {
        gl.Uniform4f(loc(p, name), v.x(), v.y(), v.z(), v.w());
    }
    void setVec3(Program& p, const char* name, const Vec3f& v) {
        gl.Uniform3f(loc(p, name), v.x(), v.y(), v.z());
    }
};

// ---- Renderer -------------------------------------------------------------------------------

Renderer::Renderer(std::unique_ptr<Impl> impl, RenderOptions options)
    : impl_(std::move(impl)), options_(options) {}

Renderer::~Renderer() = default;

core::Result<std::unique_ptr<Renderer>> Renderer::create(GlLoader loader, RenderOptions options) {
    auto gl = loadGlFunctions(loader);
    if (!gl) return core::fail(gl.error());
    auto impl = std::make_unique<Impl>();
    impl->gl = *gl;
    if (auto st = impl->init(); !st) return core::fail(st.error());
    return std::unique_ptr<Renderer>(new Renderer(std::move(impl), options));
}

void Renderer::setOptions(const RenderOptions& options) {
    options_ = options;
}

void Renderer::evictUnusedMeshes(int frames) {
    impl_->evict(frames);
}

namespace {

struct FrameSetup {
    Mat4f viewProj;
    Eigen::Matrix4d viewProjD;
    Vec3f eye;
    float scale = 1.0f;
    double floorHalf = 5.0;
};

FrameSetup frameSetup(const DrawData& data, int width, int height, float pixelScale) {
    FrameSetup f;
    const double aspect = double(width) / double(std::max(height, 1));
    f.viewProjD = data.camera.projection(aspect) * data.camera.view();
    f.viewProj = f.viewProjD.cast<float>();
    f.eye = data.camera.eye().cast<float>();
    f.scale = pixelScale > 0.0f ? pixelScale : std::max(float(height) / 720.0f, 0.5f);
    if (data.grid.halfExtent > 0.0) {
        f.floorHalf = data.grid.halfExtent;
    } else {
        const Eigen::AlignedBox3d b = bounds(data);
        double reach = 3.0;
        if (!b.isEmpty())
            reach = std::max({reach, std::abs(b.min().x()), std::abs(b.max().x()),
                              std::abs(b.min().y()), std::abs(b.max().y())}) +
                    2.0;
        const double step = 4.0 * std::max(data.grid.spacing, 0.01);
        f.floorHalf = std::ceil(reach / step) * step;
    }
    return f;
}

/// Quadratic Bezier through `from`, the lifted apex, and `to`, as a point list.
std::vector<Eigen::Vector3d> arrowArc(const Arrow& a, Eigen::Vector3d& apex, Eigen::Vector3d& tip,
                                      Eigen::Vector3d& tangent, double& headLength) {
    const double length = (a.to - a.from).norm();
    const double lift = a.arcHeight >= 0.0 ? a.arcHeight : 0.3 * length;
    apex = 0.5 * (a.from + a.to) + Eigen::Vector3d(0, 0, lift);
    const Eigen::Vector3d control = 2.0 * apex - 0.5 * (a.from + a.to);
    headLength = std::clamp(0.18 * length, 0.03, 0.09);
    tip = a.to;
    tangent = a.to - control;
    if (tangent.norm() < 1e-9) tangent = a.to - a.from;
    if (tangent.norm() < 1e-9) tangent = Eigen::Vector3d::UnitX();
    tangent.normalize();
    std::vector<Eigen::Vector3d> points;
    constexpr int kSteps = 32;
    for (int i = 0; i <= kSteps; ++i) {
        const double t = double(i) / kSteps;
        const Eigen::Vector3d p =
            (1 - t) * (1 - t) * a.from + 2 * (1 - t) * t * control + t * t * a.to;
        if ((p - a.to).norm() < headLength * 0.9 && i > 0) break;
        points.push_back(p);
    }
    points.push_back(a.to - tangent * headLength * 0.9);
    return points;
}

} // namespace

void Renderer::render(const DrawData& data, const RenderTarget& target) {
    Impl& r = *impl_;
    auto& gl = r.gl;
    const int w = std::max(target.width, 1);
    const int h = std::max(target.height, 1);
    ++r.frame;
    r.drawCalls = 0;
    r.triangles = 0;
    const FrameSetup f = frameSetup(data, w, h, options_.pixelScale);

    // Scene bounds for the shadow camera: only what casts shadows.
    Eigen::AlignedBox3d casters;
    for (const auto& item : data.items)
        if ((item.flags & (kGhost | kNoShadow)) == 0 && item.color.a > 0.5f) {
            const auto b = bounds(item);
            if (!b.isEmpty()) casters.extend(b);
        }
    const bool shadows = data.lighting.shadows && !casters.isEmpty() && options_.shadowMapSize > 0;
    const Vec3f towardsLight = data.lighting.towardsLight.norm() > 1e-9
                                   ? Vec3f(data.lighting.towardsLight.normalized().cast<float>())
                                   : Vec3f::UnitZ();
    Mat4f lightViewProj = Mat4f::Identity();

    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    // Items in drawing order: opaque first, then translucent ones back to front.
    std::vector<const DrawItem*> opaque;
    std::vector<std::pair<double, const DrawItem*>> translucent;
    for (const auto& item : data.items) {
        if (isTranslucent(item))
            translucent.emplace_back(
                (item.world_T_shape.translation().cast<float>() - f.eye).squaredNorm(), &item);
        else
            opaque.push_back(&item);
    }
    std::stable_sort(translucent.begin(), translucent.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    // Opaque items near to far, so the depth test rejects what later items would hide.
    std::stable_sort(opaque.begin(), opaque.end(), [&](const DrawItem* a, const DrawItem* b) {
        return (a->world_T_shape.translation().cast<float>() - f.eye).squaredNorm() <
               (b->world_T_shape.translation().cast<float>() - f.eye).squaredNorm();
    });

    // Arrowheads are lit cones, drawn with the opaque items.
    struct Head {
        Eigen::Isometry3d pose;
        Eigen::Vector3d scale;
        Rgba color;
    };
    std::vector<Head> heads;
    std::vector<std::vector<Eigen::Vector3d>> arcs;
    std::vector<Eigen::Vector3d> apexes;
    for (const auto& a : data.arrows) {
        Eigen::Vector3d apex, tip, tangent;
        double headLength = 0.05;
        arcs.push_back(arrowArc(a, apex, tip, tangent, headLength));
        apexes.push_back(apex);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = rotationFromZ(tangent);
        pose.translation() = tip - tangent * headLength;
        heads.push_back({pose, {headLength * 0.38, headLength * 0.38, headLength}, a.color});
    }

    // ---- shadow pass ----
    if (shadows) {
        const int size = std::clamp(options_.shadowMapSize, 256, 8192);
        r.ensureShadow(size);
        const Vec3f centre = casters.center().cast<float>();
        const float radius = std::max(0.5f * float(casters.diagonal().norm()), 0.1f) * 1.05f;
        const Vec3f lightEye = centre + towardsLight * radius * 2.0f;
        lightViewProj = orthographic(-radius, radius, -radius, radius, 0.01f, radius * 4.0f) *
                        lookAt(lightEye, centre, Vec3f::UnitZ());
        gl.BindFramebuffer(GL_FRAMEBUFFER, r.shadowFbo);
        gl.Viewport(0, 0, size, size);
        gl.Clear(GL_DEPTH_BUFFER_BIT);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(1.5f, 3.0f);
        gl.Disable(GL_CULL_FACE);
        gl.UseProgram(r.depth.id);
        r.setMat4(r.depth, "uViewProj", lightViewProj);
        for (const auto& item : data.items) {
            if ((item.flags & (kGhost | kNoShadow)) != 0 || item.color.a <= 0.5f) continue;
            Eigen::Vector3d scale;
            const GpuMesh* mesh = r.meshFor(item.shape, scale);
            if (mesh == nullptr) continue;
            r.setMat4(r.depth, "uModel", Impl::modelMatrix(item.world_T_shape, scale));
            r.draw(*mesh);
        }
        for (const auto& head : heads) {
            r.setMat4(r.depth, "uModel", Impl::modelMatrix(head.pose, head.scale));
            r.draw(r.cone);
        }
        gl.Disable(GL_POLYGON_OFFSET_FILL);
    }

    // ---- main pass ----
    r.ensureFrame(w, h, options_.samples);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.frameFbo);
    gl.Viewport(0, 0, w, h);
    gl.ClearDepth(1.0);
    gl.Clear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(r.background.id);
    const Vec3f top(data.backgroundTop.r, data.backgroundTop.g, data.backgroundTop.b);
    const Vec3f bottom(data.backgroundBottom.r, data.backgroundBottom.g, data.backgroundBottom.b);
    r.setVec3(r.background, "uTop", top);
    r.setVec3(r.background, "uBottom", bottom);
    gl.BindVertexArray(r.emptyVao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);

    gl.UseProgram(r.lit.id);
    r.setMat4(r.lit, "uViewProj", f.viewProj);
    r.setMat4(r.lit, "uLightViewProj", lightViewProj);
    r.setVec3(r.lit, "uTowardsLight", towardsLight);
    r.setVec3(r.lit, "uEye", f.eye);
    gl.Uniform1f(r.loc(r.lit, "uAmbient"), data.lighting.ambient);
    gl.Uniform1f(r.loc(r.lit, "uDiffuse"), data.lighting.diffuse);
    gl.Uniform1i(r.loc(r.lit, "uShadows"), shadows ? 1 : 0);
    gl.Uniform1f(r.loc(r.lit, "uShadowTexel"), 1.0f / float(std::max(r.shadowSize, 1)));
    gl.Uniform1i(r.loc(r.lit, "uShadowMap"), 1);
    gl.ActiveTexture(GL_TEXTURE1);
    if (r.shadowTexture == 0) r.ensureShadow(256);
    gl.BindTexture(GL_TEXTURE_2D, r.shadowTexture);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.frameFbo);

    const Eigen::Vector4f noTint(0, 0, 0, 0);
    auto drawLit = [&](const Eigen::Isometry3d& pose, const Shape& shape, const Rgba& color,
                       const Eigen::Vector4f& tint, float alpha) {
        Eigen::Vector3d scale;
        const GpuMesh* mesh = r.meshFor(shape, scale);
        if (mesh == nullptr) return;
        const Mat4f model = Impl::modelMatrix(pose, scale);
        r.setMat4(r.lit, "uModel", model);
        r.setMat3(r.lit, "uNormalMat", Impl::normalMatrix(model));
        Eigen::Vector4f c = linear(color);
        c.w() = alpha;
        r.setVec4(r.lit, "uColor", c);
        r.setVec4(r.lit, "uTint", tint);
        // User meshes may have any winding: draw both faces (the shader flips normals).
        if (shape.kind == ShapeKind::Mesh)
            gl.Disable(GL_CULL_FACE);
        else
            gl.Enable(GL_CULL_FACE);
        r.draw(*mesh);
    };
    auto tintFor = [&](const DrawItem& item) {
        if ((item.flags & kSelected) == 0) return noTint;
        Eigen::Vector4f t = linear(data.selectionColor);
        t.w() = 0.18f;
        return t;
    };

    gl.CullFace(GL_BACK);
    for (const DrawItem* item : opaque)
        drawLit(item->world_T_shape, item->shape, item->color, tintFor(*item), 1.0f);
    for (const auto& head : heads)
        drawLit(head.pose, Shape{ShapeKind::Cone, head.scale, nullptr}, head.color, noTint, 1.0f);
    // The floor after the items: the depth test then skips its hidden fragments.
    if (data.grid.visible) {
        gl.Uniform1i(r.loc(r.lit, "uGrid"), 1);
        gl.Uniform1f(r.loc(r.lit, "uGridSpacing"), float(std::max(data.grid.spacing, 0.01)));
        gl.Uniform1f(r.loc(r.lit, "uGridFade"), float(f.floorHalf));
        const Eigen::Vector4f lc = linear(data.grid.lineColor);
        r.setVec3(r.lit, "uGridLine", lc.head<3>());
        Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
        floor.translation().z() = kFloorZ;
        const Mat4f model =
            Impl::modelMatrix(floor, Eigen::Vector3d(8 * f.floorHalf, 8 * f.floorHalf, 1.0));
        r.setMat4(r.lit, "uModel", model);
        const Eigen::Vector4f fog = linear(data.backgroundBottom);
        r.setVec3(r.lit, "uFogColor", fog.head<3>());
        r.setMat3(r.lit, "uNormalMat", Mat3f::Identity());
        r.setVec4(r.lit, "uColor", linear(data.grid.floorColor));
        r.setVec4(r.lit, "uTint", noTint);
        gl.Disable(GL_CULL_FACE);
        r.draw(r.quad);
        gl.Uniform1i(r.loc(r.lit, "uGrid"), 0);
    }

    // ---- translucent items ----
    if (!translucent.empty()) {
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.DepthMask(GL_FALSE);
        for (const auto& [dist, item] : translucent) {
            float alpha = item->color.a;
            if ((item->flags & kGhost) != 0) alpha = std::min(alpha, 0.38f);
            if ((item->flags & kTransparent) != 0) alpha = std::min(alpha, 0.6f);
            drawLit(item->world_T_shape, item->shape, item->color, tintFor(*item), alpha);
        }
        gl.DepthMask(GL_TRUE);
        gl.Disable(GL_BLEND);
    }
    gl.Disable(GL_CULL_FACE);

    // ---- support surfaces ----
    std::vector<float> lineVerts;
    std::vector<LineRange> lineRanges;
    std::vector<float> pointVerts;
    std::vector<PointRange> pointRanges;
    auto addPolyline = [&](const std::vector<Eigen::Vector3d>& pts, const Rgba& color,
                           float widthPx, bool through, bool joins, float dotSize) {
        if (pts.size() < 2) return;
        LineRange range;
        range.first = GLint(lineVerts.size() / 7);
        range.color = color;
        range.width = widthPx * f.scale;
        range.throughObjects = through;
        for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            const Vec3f a = pts[i].cast<float>();
            const Vec3f b = pts[i + 1].cast<float>();
            const std::array<std::tuple<Vec3f, Vec3f, float>, 6> corners = {
                {{a, b, 1.f}, {a, b, -1.f}, {b, a, 1.f}, {a, b, 1.f}, {b, a, 1.f}, {b, a, -1.f}}};
            for (const auto& [p, o, s] : corners)
                lineVerts.insert(lineVerts.end(), {p.x(), p.y(), p.z(), o.x(), o.y(), o.z(), s});
        }
        range.count = GLsizei(lineVerts.size() / 7) - range.first;
        lineRanges.push_back(range);
        if (joins || dotSize > 0.0f) {
            PointRange pr;
            pr.first = GLint(pointVerts.size() / 3);
            pr.color = color;
            pr.size = std::max(dotSize, widthPx) * f.scale;
            for (const auto& p : pts)
                pointVerts.insert(pointVerts.end(), {float(p.x()), float(p.y()), float(p.z())});
            pr.count = GLsizei(pointVerts.size() / 3) - pr.first;
            pointRanges.push_back(pr);
        }
    };

    if (!data.surfaces.empty()) {
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.DepthMask(GL_FALSE);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(-2.0f, -4.0f);
        gl.UseProgram(r.flat.id);
        r.setMat4(r.flat, "uViewProj", f.viewProj);
        for (const auto& s : data.surfaces) {
            Eigen::Isometry3d pose = s.world_T_surface;
            pose.translation() += pose.linear().col(2) * 0.002;
            r.setMat4(r.flat, "uModel",
                      Impl::modelMatrix(pose, Eigen::Vector3d(s.size.x(), s.size.y(), 1.0)));
            r.setVec4(r.flat, "uColor", {s.color.r, s.color.g, s.color.b, s.color.a});
            r.draw(r.quad);
            std::vector<Eigen::Vector3d> border;
            for (const auto& [x, y] : std::array<std::pair<double, double>, 5>{
                     {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}}})
                border.push_back(pose * Eigen::Vector3d(x * s.size.x(), y * s.size.y(), 0.001));
            addPolyline(border, Rgba{s.color.r, s.color.g, s.color.b, 1.0f}, 2.0f, false, true,
                        0.0f);
        }
        gl.Disable(GL_POLYGON_OFFSET_FILL);
        gl.DepthMask(GL_TRUE);
        gl.Disable(GL_BLEND);
    }

    // ---- polylines and arrow arcs ----
    for (const auto& pl : data.polylines)
        addPolyline(pl.points, pl.color, pl.widthPx, pl.showThroughObjects, true,
                    pl.markPoints ? pl.widthPx * 2.2f : 0.0f);
    for (std::size_t i = 0; i < data.arrows.size(); ++i)
        addPolyline(arcs[i], data.arrows[i].color, 3.5f, true, true, 0.0f);

    if (!lineRanges.empty()) {
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.DepthMask(GL_FALSE);
        gl.BindBuffer(GL_ARRAY_BUFFER, r.lineVbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(lineVerts.size() * sizeof(float)),
                      lineVerts.data(), GL_STREAM_DRAW);
        gl.BindBuffer(GL_ARRAY_BUFFER, r.pointVbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(pointVerts.size() * sizeof(float)),
                      pointVerts.data(), GL_STREAM_DRAW);
        gl.Enable(GL_PROGRAM_POINT_SIZE);
        // Hidden parts first, faintly, for lines that show through; then the visible parts.
        for (int pass = 0; pass < 2; ++pass) {
            gl.DepthFunc(pass == 0 ? GL_GREATER : GL_LEQUAL);
            gl.UseProgram(r.line.id);
            r.setMat4(r.line, "uViewProj", f.viewProj);
            gl.Uniform2f(r.loc(r.line, "uViewport"), float(w), float(h));
            gl.Uniform1f(r.loc(r.line, "uDepthBias"), 0.0004f);
            gl.BindVertexArray(r.lineVao);
            for (const auto& lr : lineRanges) {
                if (pass == 0 && !lr.throughObjects) continue;
                const float a = pass == 0 ? lr.color.a * 0.3f : lr.color.a;
                gl.Uniform4f(r.loc(r.line, "uColor"), lr.color.r, lr.color.g, lr.color.b, a);
                gl.Uniform1f(r.loc(r.line, "uWidth"), lr.width);
                gl.DrawArrays(GL_TRIANGLES, lr.first, lr.count);
                ++r.drawCalls;
            }
            gl.UseProgram(r.point.id);
            r.setMat4(r.point, "uViewProj", f.viewProj);
            gl.Uniform1f(r.loc(r.point, "uDepthBias"), 0.0004f);
            gl.BindVertexArray(r.pointVao);
            for (std::size_t i = 0; i < pointRanges.size(); ++i) {
                const auto& pr = pointRanges[i];
                if (pass == 0) continue;
                gl.Uniform4f(r.loc(r.point, "uColor"), pr.color.r, pr.color.g, pr.color.b,
                             pr.color.a);
                gl.Uniform1f(r.loc(r.point, "uSize"), pr.size);
                gl.DrawArrays(GL_POINTS, pr.first, pr.count);
                ++r.drawCalls;
            }
        }
        gl.DepthFunc(GL_LEQUAL);
        gl.Disable(GL_PROGRAM_POINT_SIZE);
        gl.DepthMask(GL_TRUE);
        gl.Disable(GL_BLEND);
    }

    // ---- selection and hover outlines ----
    const bool anyMarked = std::any_of(data.items.begin(), data.items.end(), [](const auto& i) {
        return (i.flags & (kSelected | kHovered)) != 0;
    });
    if (anyMarked) {
        r.ensureMask(w, h);
        gl.BindFramebuffer(GL_FRAMEBUFFER, r.maskFbo);
        gl.Viewport(0, 0, w, h);
        gl.ClearColor(0, 0, 0, 0);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        gl.Disable(GL_DEPTH_TEST);
        gl.Enable(GL_BLEND);
        gl.BlendFunc(GL_ONE, GL_ONE);
        gl.UseProgram(r.flat.id);
        r.setMat4(r.flat, "uViewProj", f.viewProj);
        for (const auto& item : data.items) {
            if ((item.flags & (kSelected | kHovered)) == 0) continue;
            Eigen::Vector3d scale;
            const GpuMesh* mesh = r.meshFor(item.shape, scale);
            if (mesh == nullptr) continue;
            r.setMat4(r.flat, "uModel", Impl::modelMatrix(item.world_T_shape, scale));
            r.setVec4(r.flat, "uColor",
                      {(item.flags & kSelected) != 0 ? 1.f : 0.f,
                       (item.flags & kHovered) != 0 ? 1.f : 0.f, 0.f, 1.f});
            r.draw(*mesh);
        }
        gl.BindFramebuffer(GL_FRAMEBUFFER, r.frameFbo);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.UseProgram(r.outline.id);
        gl.ActiveTexture(GL_TEXTURE2);
        gl.BindTexture(GL_TEXTURE_2D, r.maskTexture);
        gl.Uniform1i(r.loc(r.outline, "uMask"), 2);
        gl.Uniform2f(r.loc(r.outline, "uTexel"), 1.0f / float(w), 1.0f / float(h));
        gl.Uniform1f(r.loc(r.outline, "uRadius"), std::clamp(2.5f * f.scale, 1.0f, 5.0f));
        const Rgba& s = data.selectionColor;
        const Rgba& hv = data.hoverColor;
        gl.Uniform4f(r.loc(r.outline, "uSelect"), s.r, s.g, s.b, s.a);
        gl.Uniform4f(r.loc(r.outline, "uHover"), hv.r, hv.g, hv.b, hv.a);
        gl.BindVertexArray(r.emptyVao);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        ++r.drawCalls;
        gl.ActiveTexture(GL_TEXTURE0);
        gl.Disable(GL_BLEND);
        gl.Enable(GL_DEPTH_TEST);
    }

    // ---- labels (arrow labels and free labels), screen space ----
    struct PlacedLabel {
        Eigen::Vector3d anchor;
        const std::string* text;
        Rgba color;
        Rgba background;
    };
    std::vector<PlacedLabel> placed;
    for (std::size_t i = 0; i < data.arrows.size(); ++i)
        if (!data.arrows[i].label.empty())
            placed.push_back({apexes[i], &data.arrows[i].label, data.arrows[i].color,
                              Rgba{1.f, 1.f, 1.f, 0.85f}});
    for (const auto& l : data.labels)
        if (!l.text.empty()) placed.push_back({l.position, &l.text, l.color, l.background});
    if (!placed.empty()) {
        const int textScale = std::max(1, int(std::lround(2.0f * f.scale)));
        std::vector<float> verts;
        auto quadAt = [&](float x0, float y0, float x1, float y1, int glyphCell, const Rgba& c) {
            const float cw = 1.0f / float(kFontColumns * kFontCellW);
            const float ch = 1.0f / float(kFontRows * kFontCellH);
            const int col = glyphCell % kFontColumns;
            const int row = glyphCell / kFontColumns;
            float u0 = float(col * kFontCellW) * cw;
            float v0 = float(row * kFontCellH) * ch;
            float u1 = u0 + float(kGlyphWidth) * cw;
            float v1 = v0 + float(kGlyphHeight) * ch;
            if (glyphCell == kSolidGlyph) { // sample the middle of the solid cell
                u0 = u1 = u0 + 2.5f * cw;
                v0 = v1 = v0 + 3.5f * ch;
            }
            const std::array<std::array<float, 4>, 6> corners = {{{x0, y0, u0, v0},
                                                                  {x1, y0, u1, v0},
                                                                  {x1, y1, u1, v1},
                                                                  {x0, y0, u0, v0},
                                                                  {x1, y1, u1, v1},
                                                                  {x0, y1, u0, v1}}};
            for (const auto& q : corners)
                verts.insert(verts.end(), {q[0], q[1], q[2], q[3], c.r, c.g, c.b, c.a});
        };
        for (const auto& label : placed) {
            const Eigen::Vector4d clip = f.viewProjD * label.anchor.homogeneous();
            if (clip.w() <= 1e-6) continue;
            const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
            if (std::abs(ndc.x()) > 1.2 || std::abs(ndc.y()) > 1.2 || ndc.z() > 1.0) continue;
            const float px = float(std::round((ndc.x() * 0.5 + 0.5) * w));
            const float py = float(std::round((0.5 - ndc.y() * 0.5) * h));
            const float tw = float(textWidth(*label.text, textScale));
            const float th = float(textHeight(textScale));
            const float pad = float(2 * textScale);
            const float x0 = std::round(px - tw / 2.0f);
            const float y0 = std::round(py - th - pad * 3.0f);
            quadAt(x0 - pad, y0 - pad, x0 + tw + pad, y0 + th + pad, kSolidGlyph, label.background);
            float x = x0;
            for (char c : *label.text) {
                if (c != ' ')
                    quadAt(x, y0, x + float(kGlyphWidth * textScale),
                           y0 + float(kGlyphHeight * textScale), glyphIndex(c), label.color);
                x += float(kGlyphAdvance * textScale);
            }
        }
        gl.Disable(GL_DEPTH_TEST);
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        gl.UseProgram(r.text.id);
        gl.Uniform2f(r.loc(r.text, "uViewport"), float(w), float(h));
        gl.ActiveTexture(GL_TEXTURE3);
        gl.BindTexture(GL_TEXTURE_2D, r.fontTexture);
        gl.Uniform1i(r.loc(r.text, "uFont"), 3);
        gl.BindBuffer(GL_ARRAY_BUFFER, r.textVbo);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(verts.size() * sizeof(float)), verts.data(),
                      GL_STREAM_DRAW);
        gl.BindVertexArray(r.textVao);
        gl.DrawArrays(GL_TRIANGLES, 0, GLsizei(verts.size() / 8));
        ++r.drawCalls;
        gl.ActiveTexture(GL_TEXTURE0);
        gl.Disable(GL_BLEND);
        gl.Enable(GL_DEPTH_TEST);
    }

    // ---- resolve into the target ----
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.frameFbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target.framebuffer));
    gl.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(target.framebuffer));
    gl.BindVertexArray(0);
    gl.UseProgram(0);

    if (r.frame % 60 == 0) r.evict(120);
    stats_.drawCalls = r.drawCalls;
    stats_.triangles = r.triangles;
    stats_.cachedMeshes = r.meshes.size() + r.capsules.size();
}

std::optional<PickHit> Renderer::pick(const DrawData& data, int width, int height, int x, int y) {
    Impl& r = *impl_;
    auto& gl = r.gl;
    if (width <= 0 || height <= 0 || x < 0 || y < 0 || x >= width || y >= height)
        return std::nullopt;
    ++r.frame;
    const FrameSetup f = frameSetup(data, width, height, options_.pixelScale);
    GLint previous = 0;
    gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
    r.ensurePick(width, height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r.pickFbo);
    gl.Viewport(0, 0, width, height);
    const int glY = height - 1 - y;
    // Only the pixel asked for is rasterised.
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(x, glY, 1, 1);
    const GLuint zero[4] = {0, 0, 0, 0};
    gl.ClearBufferuiv(GL_COLOR, 0, zero);
    const GLfloat one = 1.0f;
    gl.ClearBufferfv(GL_DEPTH, 0, &one);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_CULL_FACE);
    gl.UseProgram(r.id.id);
    r.setMat4(r.id, "uViewProj", f.viewProj);
    if (data.grid.visible) {
        Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
        floor.translation().z() = kFloorZ;
        r.setMat4(r.id, "uModel",
                  Impl::modelMatrix(floor, Eigen::Vector3d(8 * f.floorHalf, 8 * f.floorHalf, 1)));
        gl.Uniform1ui(r.loc(r.id, "uId"), kFloorPickId);
        r.draw(r.quad);
    }
    for (const auto& item : data.items) {
        if ((item.flags & (kNoPick | kGhost)) != 0) continue;
        Eigen::Vector3d scale;
        const GpuMesh* mesh = r.meshFor(item.shape, scale);
        if (mesh == nullptr) continue;
        r.setMat4(r.id, "uModel", Impl::modelMatrix(item.world_T_shape, scale));
        gl.Uniform1ui(r.loc(r.id, "uId"), item.entityId);
        r.draw(*mesh);
    }
    GLuint picked = 0;
    GLfloat depth = 1.0f;
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(x, glY, 1, 1, GL_RED_INTEGER, GL_UNSIGNED_INT, &picked);
    gl.ReadPixels(x, glY, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    gl.Disable(GL_SCISSOR_TEST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
    gl.UseProgram(0);
    gl.BindVertexArray(0);
    if (depth >= 1.0f) return std::nullopt;
    const Eigen::Vector4d ndc(2.0 * (x + 0.5) / width - 1.0, 1.0 - 2.0 * (y + 0.5) / height,
                              2.0 * double(depth) - 1.0, 1.0);
    const Eigen::Vector4d world = f.viewProjD.inverse() * ndc;
    PickHit hit;
    hit.floor = picked == kFloorPickId;
    hit.entityId = hit.floor ? 0 : picked;
    hit.point = world.head<3>() / world.w();
    return hit;
}

} // namespace ts::render
