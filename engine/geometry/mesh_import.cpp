// SPDX-License-Identifier: Apache-2.0
#include "geometry/mesh_import.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <assimp/BaseImporter.h>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/text_file.h"
#include "geometry/mesh_readers.h"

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

// Every file assimp opens on our behalf goes through here: the mesh itself and whatever it
// references (glTF buffers and images, OBJ mtllib, DAE includes). Each must be a regular file
// within the size limits and, except the mesh the caller named, resolve (symlinks and ".."
// included) inside the allowed folder tree. glTF data: URIs are decoded by assimp from the
// glTF text itself, which is within the limit already.
class ImportGuard {
public:
    ImportGuard(std::string mainPath, std::string root, const MeshLimits& limits)
        : mainPath_(std::move(mainPath)), limits_(limits) {
        if (root.empty()) return; // deny every reference (imports from memory)
        if (char* real = ::realpath(root.c_str(), nullptr)) {
            root_ = real;
            std::free(real);
            if (root_.back() != '/') root_ += '/';
        }
    }

    /// The bytes of `file`, or the reason it may not be opened (also kept in refusal()).
    core::Result<std::shared_ptr<const std::string>> read(const std::string& file) {
        auto r = check(file);
        if (!r && !refusal_) refusal_ = r.error();
        return r;
    }
    [[nodiscard]] bool allowed(const std::string& file) const {
        std::string real;
        return !inside(file, real).has_value();
    }
    [[nodiscard]] const std::optional<core::Error>& refusal() const { return refusal_; }

private:
    std::string mainPath_;
    std::string root_; ///< realpath with a trailing '/', empty: nothing but the main file
    MeshLimits limits_;
    std::size_t total_ = 0;
    std::map<std::string, std::shared_ptr<const std::string>> cache_; ///< by real path
    std::optional<core::Error> refusal_;

    // The real path of `file` when it is the main file or lies inside the root.
    std::optional<core::Error> inside(const std::string& file, std::string& real) const {
        if (file == mainPath_) {
            real = file;
            return std::nullopt;
        }
        if (root_.empty())
            return core::badInput("refers to another file, '" + file +
                                  "', which is not read for a mesh given as bytes");
        char* r = ::realpath(file.c_str(), nullptr);
        if (r == nullptr) return core::notFound("refers to '" + file + "', which does not exist");
        real = r;
        std::free(r);
        if (!real.starts_with(root_))
            return core::badInput("refers to '" + file + "' (" + real +
                                  "), outside the folder tree it may read from (" +
                                  root_.substr(0, root_.size() - 1) + ")");
        return std::nullopt;
    }

    core::Result<std::shared_ptr<const std::string>> check(const std::string& file) {
        std::string real;
        if (auto e = inside(file, real)) return core::fail(*e);
        if (auto it = cache_.find(real); it != cache_.end()) return it->second;
        const std::size_t room =
            limits_.maxTotalBytes > total_ ? limits_.maxTotalBytes - total_ : 0;
        auto bytes = core::readRegularFile(real, std::min(limits_.maxFileBytes, room));
        if (!bytes) {
            core::Error e = bytes.error();
            if (auto at = e.message.find("larger than the limit"); at != std::string::npos)
                e.message.replace(at, 21, "larger than the mesh limit");
            if (file != mainPath_) e.message = "refers to '" + file + "', which " + e.message;
            if (room < limits_.maxFileBytes && e.message.find("larger than") != std::string::npos)
                e.message += " (the mesh and its references together may have " +
                             std::to_string(limits_.maxTotalBytes) + " bytes)";
            return core::fail(std::move(e));
        }
        total_ += bytes->size();
        auto shared = std::make_shared<const std::string>(std::move(*bytes));
        cache_.emplace(real, shared);
        return shared;
    }
};

class GuardedIoSystem : public Assimp::IOSystem {
public:
    explicit GuardedIoSystem(ImportGuard& guard) : guard_(guard) {}
    bool Exists(const char* file) const override { return file && guard_.allowed(file); }
    char getOsSeparator() const override { return '/'; }
    Assimp::IOStream* Open(const char* file, const char* mode) override {
        if (!file || !mode || std::strpbrk(mode, "wa+")) return nullptr; // read only
        auto bytes = guard_.read(file);
        if (!bytes) return nullptr;
        const std::string& b = **bytes;
        auto* copy = new std::uint8_t[b.size() + 1];
        std::memcpy(copy, b.data(), b.size());
        return new Assimp::MemoryIOStream(copy, b.size(), /*own=*/true);
    }
    void Close(Assimp::IOStream* stream) override { delete stream; }

private:
    ImportGuard& guard_;
};

// A PLY header declares its element counts up front, and assimp allocates for them before
// reading a vertex: 2e9 vertices in a 200-byte file end in std::bad_alloc. Every element
// takes at least one byte, so a count above the file size (or the limits) is refused here.
core::Status checkPlyHeader(std::string_view bytes, const MeshLimits& limits) {
    if (!bytes.starts_with("ply")) return {};
    std::size_t pos = 0;
    for (int line = 0; line < 10'000 && pos < bytes.size(); ++line) {
        std::size_t end = bytes.find('\n', pos);
        if (end == std::string_view::npos) end = bytes.size();
        std::string_view l = bytes.substr(pos, end - pos);
        pos = end + 1;
        if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
        if (l == "end_header") return {};
        if (!l.starts_with("element ")) continue;
        l.remove_prefix(8);
        const auto space = l.find(' ');
        if (space == std::string_view::npos) continue;
        const std::string name(l.substr(0, space));
        std::string_view count = l.substr(space + 1);
        while (!count.empty() && count.front() == ' ')
            count.remove_prefix(1);
        while (!count.empty() && count.back() == ' ')
            count.remove_suffix(1);
        unsigned long long n = 0;
        const auto [p, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
        if (ec != std::errc() || p != count.data() + count.size())
            return core::fail(core::badInput("PLY header: element '" + name +
                                             "' has a malformed count '" + std::string(count) +
                                             "'"));
        if (name == "vertex" && n > limits.maxVertices)
            return core::fail(core::badInput("PLY header declares " + std::to_string(n) +
                                             " vertices, more than the limit of " +
                                             std::to_string(limits.maxVertices)));
        if (name == "face" && n > limits.maxTriangles)
            return core::fail(core::badInput("PLY header declares " + std::to_string(n) +
                                             " faces, more than the limit of " +
                                             std::to_string(limits.maxTriangles)));
        if (n > bytes.size())
            return core::fail(core::badInput("PLY header declares " + std::to_string(n) + " " +
                                             name +
                                             " elements, but the "
                                             "file has only " +
                                             std::to_string(bytes.size()) + " bytes"));
    }
    return {};
}

core::Status checkScale(double scale) {
    if (!std::isfinite(scale) || scale <= 0.0)
        return core::fail(
            core::badInput("mesh scale must be positive, got " + std::to_string(scale)));
    return {};
}

// A reader's line, folded into the message (callers print the message of a mesh error).
core::Error withLine(core::Error e) {
    if (e.location && e.location->line > 0)
        e.message = "line " + std::to_string(e.location->line) + ": " + e.message;
    e.location.reset();
    return e;
}

// assimp tries every importer it has when the one for the extension refuses a file (a glTF
// that is not JSON goes to the OBJ, STL, ... parsers in turn), so a damaged file of one format
// reaches parsers written for others. Only the importer for the named extension stays.
// (glTF has two: version 1 and version 2.)
void keepOnlyImporterFor(Assimp::Importer& importer, const std::string& extension) {
    std::vector<Assimp::BaseImporter*> others;
    for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
        Assimp::BaseImporter* imp = importer.GetImporter(i);
        if (!imp) continue;
        std::set<std::string> extensions;
        imp->GetExtensionList(extensions);
        if (!extensions.contains(extension)) others.push_back(imp);
    }
    for (Assimp::BaseImporter* imp : others) {
        importer.UnregisterLoader(imp);
        delete imp; // unregistered loaders are no longer the importer's to delete
    }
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
                                                             const MeshLimits& limits,
                                                             const std::string& referenceRoot) {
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
    std::string root = referenceRoot;
    if (root.empty()) {
        const fs::path parent = fs::path(path).parent_path();
        root = parent.empty() ? "." : parent.string();
    }
    ImportGuard guard(path, root, limits);
    auto bytes = guard.read(path);
    if (!bytes) return withPath(bytes.error());
    if ((*bytes)->empty()) return withPath(core::badInput("file is empty"));
    if (auto s = checkPlyHeader(**bytes, limits); !s) return withPath(s.error());
    if (const std::string format = lower(ext); format == "obj" || format == "stl") {
        const fs::path folder = fs::path(path).parent_path();
        auto r =
            format == "stl"
                ? readStl(**bytes, scale, limits)
                : readObj(**bytes, scale, limits, [&](const std::string& name) -> core::Status {
                      const fs::path ref =
                          fs::path(name).is_absolute() ? fs::path(name) : folder / name;
                      if (auto b = guard.read(ref.string()); !b) return core::fail(b.error());
                      return {};
                  });
        if (!r) return withPath(withLine(r.error()));
        if (auto s = validateMesh(**r, limits); !s) return withPath(s.error());
        return r;
    }
    try {
        Assimp::Importer importer;
        keepOnlyImporterFor(importer, lower(ext));
        importer.SetIOHandler(new GuardedIoSystem(guard)); // the importer owns it
        const aiScene* scene = importer.ReadFile(path, kImportFlags);
        // A refused reference is the reason, whatever assimp made of the missing file.
        if (guard.refusal()) return withPath(*guard.refusal());
        if (!scene)
            return withPath(
                core::badInput(std::string("cannot import: ") + importer.GetErrorString()));
        auto r = convert(scene, scale, limits);
        if (!r) return withPath(r.error());
        return r;
    } catch (const std::exception& e) {
        if (guard.refusal()) return withPath(*guard.refusal());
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
    if (auto s = checkPlyHeader(bytes, limits); !s) return core::fail(s.error());
    const std::string hint = lower(extension);
    // No file may be opened: assimp serves the buffer under a magic name and hands every
    // other name (an mtllib, a glTF buffer) to this IO system, which refuses it.
    ImportGuard guard({}, {}, limits);
    if (hint == "obj" || hint == "stl") {
        auto r = hint == "stl"
                     ? readStl(bytes, scale, limits)
                     : readObj(bytes, scale, limits, [&](const std::string& name) -> core::Status {
                           if (auto b = guard.read(name); !b) return core::fail(b.error());
                           return {};
                       });
        if (!r) {
            core::Error e = withLine(r.error());
            if (guard.refusal()) e.message = "cannot import mesh: it " + guard.refusal()->message;
            return core::fail(std::move(e));
        }
        if (auto s = validateMesh(**r, limits); !s) return core::fail(s.error());
        return r;
    }
    try {
        Assimp::Importer importer;
        keepOnlyImporterFor(importer, hint);
        importer.SetIOHandler(new GuardedIoSystem(guard));
        const aiScene* scene =
            importer.ReadFileFromMemory(bytes.data(), bytes.size(), kImportFlags, hint.c_str());
        if (guard.refusal())
            return core::fail(core::badInput("cannot import mesh: it " + guard.refusal()->message));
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
