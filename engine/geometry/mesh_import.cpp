// SPDX-License-Identifier: Apache-2.0
#include "geometry/mesh_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <exception>
#include <filesystem>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace ts::geometry {

namespace {

constexpr std::array<std::string_view, 6> kExtensions = {"stl", "obj", "dae", "gltf", "glb", "ply"};

std::string lower(std::string_view s) {
    std::string out(s);
    std::ranges::transform(out, out.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!out.empty() && out.front() == '.') out.erase(out.begin());
    return out;
}

std::string supportedList() {
    std::string s;
    for (auto e : kExtensions) {
        if (!s.empty()) s += ", ";
        s += e;
    }
    return s;
}

constexpr unsigned kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_ValidateDataStructure;

// Walks the node tree applying each node's transform, so multi-part files keep their layout.
core::Status collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                     double scale, const MeshLimits& limits, TriangleMesh& out, int depth) {
    if (depth > 64) return core::fail(core::badInput("mesh node tree deeper than 64 levels"));
    const aiMatrix4x4 m = parent * node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
        if (node.mMeshes[i] >= scene.mNumMeshes)
            return core::fail(core::badInput("mesh node refers to a missing mesh"));
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        if (out.vertices.size() + mesh.mNumVertices > limits.maxVertices)
            return core::fail(core::badInput("mesh has more than " +
                                             std::to_string(limits.maxVertices) + " vertices"));
        const auto base = static_cast<std::uint32_t>(out.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D p = m * mesh.mVertices[v];
            out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3) continue;
            if (out.triangles.size() >= limits.maxTriangles)
                return core::fail(core::badInput(
                    "mesh has more than " + std::to_string(limits.maxTriangles) + " triangles"));
            std::array<std::uint32_t, 3> t{};
            for (int k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= mesh.mNumVertices)
                    return core::fail(core::badInput("mesh face index out of range"));
                t[k] = base + face.mIndices[k];
            }
            out.triangles.push_back(t);
        }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
        if (!node.mChildren[c]) continue;
        if (auto s = collect(scene, *node.mChildren[c], m, scale, limits, out, depth + 1); !s)
            return s;
    }
    return {};
}

core::Result<std::shared_ptr<const TriangleMesh>> convert(const aiScene* scene, double scale,
                                                          const MeshLimits& limits) {
    if (!scene || !scene->mRootNode) return core::fail(core::badInput("mesh file has no scene"));
    auto mesh = std::make_shared<TriangleMesh>();
    if (auto s = collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, limits, *mesh, 0); !s)
        return core::fail(s.error());
    if (auto s = validateMesh(*mesh, limits); !s) return core::fail(s.error());
    return std::shared_ptr<const TriangleMesh>(std::move(mesh));
}

core::Status checkScale(double scale) {
    if (!std::isfinite(scale) || scale <= 0.0)
        return core::fail(
            core::badInput("mesh scale must be positive, got " + std::to_string(scale)));
    return {};
}

} // namespace

bool isSupportedMeshExtension(std::string_view extension) {
    const std::string e = lower(extension);
    return std::ranges::find(kExtensions, e) != kExtensions.end();
}

core::Status validateMesh(const TriangleMesh& mesh, const MeshLimits& limits) {
    if (mesh.vertices.empty() || mesh.triangles.empty())
        return core::fail(core::badInput("mesh is empty (no triangles)"));
    for (const auto& v : mesh.vertices)
        if (!v.allFinite()) return core::fail(core::badInput("mesh has a non-finite vertex"));
    for (const auto& t : mesh.triangles)
        for (auto i : t)
            if (i >= mesh.vertices.size())
                return core::fail(core::badInput("mesh triangle index out of range"));
    const Eigen::Vector3d size = mesh.bounds().size();
    if (size.maxCoeff() > limits.maxExtent)
        return core::fail(core::badInput(
            "mesh is " + std::to_string(size.maxCoeff()) + " m across, larger than the limit of " +
            std::to_string(limits.maxExtent) + " m (check the unit scale)"));
    if (size.maxCoeff() <= 0.0) return core::fail(core::badInput("mesh has zero extent"));
    return {};
}

core::Result<std::shared_ptr<const TriangleMesh>> importMesh(const std::string& path, double scale,
                                                             const MeshLimits& limits) {
    namespace fs = std::filesystem;
    auto withPath = [&](core::Error e) {
        e.message = "mesh '" + path + "': " + e.message;
        return core::fail(std::move(e));
    };
    if (auto s = checkScale(scale); !s) return withPath(s.error());
    const std::string ext = fs::path(path).extension().string();
    if (!isSupportedMeshExtension(ext))
        return withPath(core::badInput("unsupported mesh format '" + ext +
                                       "' (accepted: " + supportedList() + ")"));
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return withPath(core::notFound("no such file"));
    const auto bytes = fs::file_size(path, ec);
    if (ec) return withPath(core::ioError("cannot read its size: " + ec.message()));
    if (bytes > limits.maxFileBytes)
        return withPath(core::badInput("file is " + std::to_string(bytes) +
                                       " bytes, larger than the mesh limit of " +
                                       std::to_string(limits.maxFileBytes)));
    if (bytes == 0) return withPath(core::badInput("file is empty"));
    try {
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, kImportFlags);
        if (!scene)
            return withPath(
                core::badInput(std::string("cannot import: ") + importer.GetErrorString()));
        auto r = convert(scene, scale, limits);
        if (!r) return withPath(r.error());
        return r;
    } catch (const std::exception& e) {
        return withPath(core::badInput(std::string("cannot import: ") + e.what()));
    } catch (...) {
        return withPath(core::badInput("cannot import: unknown importer failure"));
    }
}

core::Result<std::shared_ptr<const TriangleMesh>> importMeshFromMemory(std::string_view bytes,
                                                                       std::string_view extension,
                                                                       double scale,
                                                                       const MeshLimits& limits) {
    if (auto s = checkScale(scale); !s) return core::fail(s.error());
    if (!isSupportedMeshExtension(extension))
        return core::fail(core::badInput("unsupported mesh format '" + std::string(extension) +
                                         "' (accepted: " + supportedList() + ")"));
    if (bytes.size() > limits.maxFileBytes)
        return core::fail(core::badInput("mesh data larger than the limit of " +
                                         std::to_string(limits.maxFileBytes) + " bytes"));
    if (bytes.empty()) return core::fail(core::badInput("mesh data is empty"));
    const std::string hint = lower(extension);
    try {
        Assimp::Importer importer;
        const aiScene* scene =
            importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, hint.c_str());
        if (!scene)
            return core::fail(
                core::badInput(std::string("cannot import mesh: ") + importer.GetErrorString()));
        return convert(scene, scale, limits);
    } catch (const std::exception& e) {
        return core::fail(core::badInput(std::string("cannot import mesh: ") + e.what()));
    } catch (...) {
        return core::fail(core::badInput("cannot import mesh: unknown importer failure"));
    }
}

} // namespace ts::geometry
