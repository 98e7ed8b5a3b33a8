// SPDX-License-Identifier: Apache-2.0
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "geometry/mesh_import.h"

namespace ts::geometry {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTetraStl = R"(solid t
facet normal 0 0 -1
 outer loop
  vertex 0 0 0
  vertex 10 0 0
  vertex 0 10 0
 endloop
endfacet
facet normal 0 -1 0
 outer loop
  vertex 0 0 0
  vertex 0 0 10
  vertex 10 0 0
 endloop
endfacet
facet normal -1 0 0
 outer loop
  vertex 0 0 0
  vertex 0 10 0
  vertex 0 0 10
 endloop
endfacet
facet normal 1 1 1
 outer loop
  vertex 10 0 0
  vertex 0 0 10
  vertex 0 10 0
 endloop
endfacet
endsolid t
)";

constexpr const char* kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.5\nf 1 2 3 4\n";

struct TempDir {
    fs::path path = fs::temp_directory_path() / ("ts_mesh_" + std::to_string(::getpid()));
    TempDir() { fs::create_directories(path); }
    ~TempDir() { fs::remove_all(path); }
    std::string write(const std::string& name, const std::string& text) const {
        const auto p = path / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
};

TEST(MeshImport, StlWithScale) {
    TempDir dir;
    auto m = importMesh(dir.write("t.stl", kTetraStl), 0.01); // cm → m
    ASSERT_TRUE(m) << m.error().format();
    EXPECT_EQ((*m)->triangles.size(), 4u);
    const Aabb b = (*m)->bounds();
    EXPECT_TRUE(b.max.isApprox(Eigen::Vector3d(0.1, 0.1, 0.1), 1e-12));
    EXPECT_TRUE(b.min.isApprox(Eigen::Vector3d::Zero(), 1e-12));
}

TEST(MeshImport, ObjIsTriangulated) {
    TempDir dir;
    auto m = importMesh(dir.write("q.obj", kQuadObj));
    ASSERT_TRUE(m) << m.error().format();
    EXPECT_EQ((*m)->triangles.size(), 2u);
    auto mem = importMeshFromMemory(kQuadObj, "obj");
    ASSERT_TRUE(mem) << mem.error().format();
    EXPECT_EQ((*mem)->triangles.size(), 2u);
}

TEST(MeshImport, RejectsBadInput) {
    TempDir dir;
    // Unsupported format, even with valid content.
    auto r = importMesh(dir.write("t.3ds", kTetraStl));
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("unsupported mesh format"), std::string::npos);
    // Missing and empty files.
    EXPECT_FALSE(importMesh((dir.path / "none.stl").string()));
    EXPECT_FALSE(importMesh(dir.write("e.stl", "")));
    // Larger than the size limit: refused before assimp reads it.
    MeshLimits small;
    small.maxFileBytes = 100;
    r = importMesh(dir.write("big.stl", kTetraStl), 1.0, small);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("larger than the mesh limit"), std::string::npos);
    // Larger than the extent limit (a file in millimetres read as metres).
    r = importMesh(dir.write("huge.stl", kTetraStl), 10.0);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("check the unit scale"), std::string::npos);
    // Garbage, a bad scale, an empty solid, non-finite vertices.
    EXPECT_FALSE(importMesh(dir.write("g.stl", "solid x\nfacet normal what\n")));
    EXPECT_FALSE(importMesh(dir.write("ok.stl", kTetraStl), -1.0));
    EXPECT_FALSE(importMesh(dir.write("empty.stl", "solid e\nendsolid e\n")));
    EXPECT_FALSE(importMeshFromMemory("v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "obj"));
    EXPECT_FALSE(importMeshFromMemory(kQuadObj, "fbx"));
    EXPECT_TRUE(isSupportedMeshExtension(".GLB"));
    EXPECT_FALSE(isSupportedMeshExtension("blend"));
}

TEST(MeshImport, ObjReaderTakesTheUsualForms) {
    // v/vt/vn forms, negative (relative) indices, a continued line, comments, a polygon fanned
    // into triangles, a vertex colour, and statements without geometry.
    const std::string obj = "# a pentagon and a triangle\n"
                            "o part\ng side\ns 1\nusemtl red\n"
                            "v 0 0 0 1 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 2 0\nv -0.5 1 0\n"
                            "vt 0 0\nvn 0 0 1\n"
                            "f 1/1/1 2//1 3/1 \\\n 4 5\n"
                            "v 0 0 1\nf -1 -6 -5\n";
    auto m = importMeshFromMemory(obj, "obj");
    ASSERT_TRUE(m) << m.error().format();
    EXPECT_EQ((*m)->vertices.size(), 6u);
    ASSERT_EQ((*m)->triangles.size(), 4u); // 3 from the pentagon, 1 from the triangle
    EXPECT_EQ((*m)->triangles[2], (std::array<std::uint32_t, 3>{0, 3, 4}));
    EXPECT_EQ((*m)->triangles[3], (std::array<std::uint32_t, 3>{5, 0, 1}));
}

TEST(MeshImport, MalformedObjLinesAreErrorsWithTheirLine) {
    const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const std::pair<std::string, std::string> cases[] = {
        {v3 + "f 1 2 9\n", "line 4: face refers to vertex 9, but the file has only 3"},
        {v3 + "f 1 2\n", "line 4: face needs at least three vertices"},
        {v3 + "f 1 x 3\n", "line 4: face vertex 'x' is not a vertex index"},
        {v3 + "f 0 1 2\n", "line 4: face vertex '0' is not a vertex index"},
        {v3 + "f -4 -1 -2\n", "line 4: face refers to vertex -4 before the first one"},
        {"v 0 0\n", "line 1: vertex needs three coordinates"},
        {"v 0 0 1e999\n", "line 1: vertex coordinate '1e999' is not a finite number"},
        {"\n\nv 0 0 0 red\n", "line 3: vertex has a non-numeric value 'red'"},
        {"mtllib\n", "line 1: mtllib names no file"},
    };
    for (const auto& [text, expected] : cases) {
        auto r = importMeshFromMemory(text, "obj");
        ASSERT_FALSE(r) << text;
        EXPECT_NE(r.error().message.find(expected), std::string::npos)
            << text << " -> " << r.error().message;
    }
    // The path and the line, from a file.
    TempDir dir;
    auto r = importMesh(dir.write("bad.obj", v3 + "f 1 2 3\nf 1 2 4\n"));
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("bad.obj': line 5: face refers to vertex 4"),
              std::string::npos)
        << r.error().message;
}

TEST(MeshImport, ObjLimitsAreCheckedWhileReading) {
    MeshLimits small;
    small.maxVertices = 3;
    auto r = importMeshFromMemory(std::string(kQuadObj), "obj", 1.0, small);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("more than 3 vertices"), std::string::npos);
    small = {};
    small.maxTriangles = 1;
    r = importMeshFromMemory(std::string(kQuadObj), "obj", 1.0, small);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("more than 1 triangles"), std::string::npos);
}

/// A binary STL of `count` declared triangles and the facets given (12 floats each, normal
/// first), optionally with a header that begins with "solid" as some exporters write.
std::string binaryStl(std::uint32_t count, const std::vector<std::array<float, 12>>& facets,
                      bool solidHeader = false) {
    std::string out(80, ' ');
    if (solidHeader) out.replace(0, 11, "solid robot");
    out.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& f : facets) {
        out.append(reinterpret_cast<const char*>(f.data()), 48);
        out.append(2, '\0');
    }
    return out;
}

TEST(MeshImport, BinaryStlJoinsVerticesAndMayBeginWithSolid) {
    const std::vector<std::array<float, 12>> two = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                                                    {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (bool solid : {false, true}) {
        auto m = importMeshFromMemory(binaryStl(2, two, solid), "stl", 0.5);
        ASSERT_TRUE(m) << m.error().format();
        EXPECT_EQ((*m)->triangles.size(), 2u);
        EXPECT_EQ((*m)->vertices.size(), 4u) << "shared corners are one vertex";
        EXPECT_TRUE((*m)->bounds().max.isApprox(Eigen::Vector3d(0.5, 0.5, 0.0)));
    }
    // A count that does not match the size, and a lying count, are refused before allocating.
    auto r = importMeshFromMemory(binaryStl(3, two), "stl");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("declares 3 triangles, which take 234 bytes, but it has 184"),
              std::string::npos)
        << r.error().message;
    MeshLimits small;
    small.maxTriangles = 1;
    r = importMeshFromMemory(binaryStl(2, two), "stl", 1.0, small);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("more than the limit of 1"), std::string::npos);
    const float inf = std::numeric_limits<float>::infinity();
    r = importMeshFromMemory(binaryStl(1, {{0, 0, 1, inf, 0, 0, 1, 0, 0, 0, 1, 0}}), "stl");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("triangle 1 has a non-finite vertex"), std::string::npos);
}

TEST(MeshImport, MalformedAsciiStlIsAnErrorWithTheLine) {
    auto m = importMeshFromMemory(kTetraStl, "stl");
    ASSERT_TRUE(m) << m.error().format();
    EXPECT_EQ((*m)->vertices.size(), 4u);
    const std::pair<std::string, std::string> cases[] = {
        {"solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 x\n",
         "line 4: expected a finite number, found 'x'"},
        {"solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n endloop\n",
         "line 5: expected 'vertex', found 'endloop'"},
        {"solid t\nfacet normal 0 0 1\n outer loop\n", "expected 'vertex', found the end"},
        {"solid t\nfacet oops\n", "line 2: expected 'normal', found 'oops'"},
        {"solid t\nendsolid t\njunk\n", "line 3: expected 'solid', found 'junk'"},
        {"facet normal 0 0 1\n", "not an STL file"},
    };
    for (const auto& [text, expected] : cases) {
        auto r = importMeshFromMemory(text, "stl");
        ASSERT_FALSE(r) << text;
        EXPECT_NE(r.error().message.find(expected), std::string::npos)
            << text << " -> " << r.error().message;
    }
}

// A file the importer for its extension refuses is not handed to the other parsers: assimp's
// OBJ parser crashed on these bytes when a glTF importer passed them on (found by fuzzing).
TEST(MeshImport, NoOtherFormatsParserReadsARefusedFile) {
    const std::string objLike = "mtllib 9\n normal";
    for (const char* ext : {"gltf", "glb", "dae", "ply", "stl"}) {
        auto r = importMeshFromMemory(objLike, ext);
        EXPECT_FALSE(r) << ext << " read OBJ text";
    }
    // A valid OBJ named .stl is not read as OBJ either.
    EXPECT_FALSE(importMeshFromMemory(kQuadObj, "stl"));
    EXPECT_FALSE(importMeshFromMemory(kTetraStl, "ply"));
    // The right extension still reads it.
    EXPECT_TRUE(importMeshFromMemory(kTetraStl, "stl"));
    EXPECT_FALSE(importMeshFromMemory(objLike, "obj")); // no triangles, and no crash
}

// --- hostile files: everything assimp opens is checked ---------------------------------------

/// Three float vertices (0,0,0) (0.1,0,0) (0,0.1,0): one triangle, 36 bytes.
std::string triangleBytes() {
    const float v[9] = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
    return std::string(reinterpret_cast<const char*>(v), sizeof v);
}
/// The same bytes as a base64 data: URI.
constexpr const char* kTriangleDataUri =
    "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAzczMPQAAAAAAAAAAAAAAAM3MzD0AAAAA";

/// A glTF whose one triangle's vertices come from the buffer at `uri`.
std::string gltfWithBuffer(const std::string& uri) {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "buffers": [{"uri": ")" +
           uri + R"(", "byteLength": 36}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [0.1, 0.1, 0]}]})";
}

/// dir/outside.bin (a valid buffer someone else owns) and dir/world/ (the mesh's folder).
struct HostileDir : TempDir {
    fs::path world = path / "world";
    HostileDir() {
        fs::create_directories(world);
        write("outside.bin", triangleBytes());
        write("outside.mtl", "newmtl stolen\nKd 1 0 0\n");
    }
    std::string inWorld(const std::string& name, const std::string& text) const {
        return write("world/" + name, text);
    }
};

TEST(MeshImport, GltfBufferInsideTheFolderAndDataUrisLoad) {
    HostileDir dir;
    dir.inWorld("tri.bin", triangleBytes());
    auto file = importMesh(dir.inWorld("file.gltf", gltfWithBuffer("tri.bin")));
    ASSERT_TRUE(file) << file.error().format();
    EXPECT_EQ((*file)->triangles.size(), 1u);
    auto data = importMesh(dir.inWorld("data.gltf", gltfWithBuffer(kTriangleDataUri)));
    ASSERT_TRUE(data) << data.error().format();
    EXPECT_EQ((*data)->triangles.size(), 1u);
}

TEST(MeshImport, GltfBufferOutsideTheFolderTreeIsRefused) {
    HostileDir dir;
    const std::string outside = (dir.path / "outside.bin").string();
    ASSERT_EQ(::symlink(outside.c_str(), (dir.world / "link.bin").c_str()), 0);
    for (const std::string& uri : {std::string("../outside.bin"), "../../../../../../.." + outside,
                                   outside, std::string("link.bin")}) {
        auto r = importMesh(dir.inWorld("escape.gltf", gltfWithBuffer(uri)));
        ASSERT_FALSE(r) << uri << ": the bytes of a file outside the mesh's folder were read";
        // assimp joins an absolute URI to the folder, which then names nothing: refused too.
        const std::string& m = r.error().message;
        EXPECT_TRUE(m.find("outside the folder tree") != std::string::npos ||
                    (uri == outside && m.find("does not exist") != std::string::npos))
            << uri << ": " << m;
    }
    // A mesh in a subfolder may use a buffer elsewhere in the root's tree (the world loader
    // passes the world's folder), never above it.
    fs::create_directories(dir.world / "meshes");
    dir.inWorld("tri.bin", triangleBytes());
    const std::string nested = dir.inWorld("meshes/up.gltf", gltfWithBuffer("../tri.bin"));
    EXPECT_FALSE(importMesh(nested)); // default root: the mesh's own folder
    EXPECT_TRUE(importMesh(nested, 1.0, {}, dir.world.string()));
    EXPECT_FALSE(importMesh(dir.inWorld("meshes/up2.gltf", gltfWithBuffer("../../outside.bin")),
                            1.0, {}, dir.world.string()));
}

TEST(MeshImport, ObjMaterialLibraryOutsideTheFolderTreeIsRefused) {
    HostileDir dir;
    const std::string obj = std::string("mtllib ../outside.mtl\n") + kQuadObj;
    auto r = importMesh(dir.inWorld("m.obj", obj));
    ASSERT_FALSE(r) << "the OBJ's mtllib outside the folder was read";
    EXPECT_NE(r.error().message.find("outside the folder tree"), std::string::npos)
        << r.error().message;
    dir.inWorld("inside.mtl", "newmtl ok\nKd 0 1 0\n");
    auto ok = importMesh(dir.inWorld("ok.obj", std::string("mtllib inside.mtl\n") + kQuadObj));
    EXPECT_TRUE(ok) << ok.error().format();
}

TEST(MeshImport, ReferencesFromMemoryAreNeverOpened) {
    auto r = importMeshFromMemory(gltfWithBuffer("outside.bin"), "gltf");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().message.find("not read for a mesh given as bytes"), std::string::npos)
        << r.error().message;
}

TEST(MeshImport, SpecialFilesAreNamedAndNeverBlock) {
    HostileDir dir;
    // The mesh itself: a directory, a FIFO (opening it would block forever), a symlink loop.
    fs::create_directories(dir.world / "dir.stl");
    auto d = importMesh((dir.world / "dir.stl").string());
    ASSERT_FALSE(d);
    EXPECT_NE(d.error().message.find("is a directory"), std::string::npos) << d.error().message;
    const std::string fifo = (dir.world / "fifo.stl").string();
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    auto f = importMesh(fifo);
    ASSERT_FALSE(f);
    EXPECT_NE(f.error().message.find("FIFO"), std::string::npos) << f.error().message;
    const std::string a = (dir.world / "a.stl").string(), b = (dir.world / "b.stl").string();
    ASSERT_EQ(::symlink(b.c_str(), a.c_str()), 0);
    ASSERT_EQ(::symlink(a.c_str(), b.c_str()), 0);
    auto loop = importMesh(a);
    ASSERT_FALSE(loop);
    EXPECT_NE(loop.error().message.find("symlink loop"), std::string::npos) << loop.error().message;
    for (const auto* e : {&d, &f, &loop})
        EXPECT_EQ(e->error().message.find("no such file"), std::string::npos) << e->error().message;
    // A referenced buffer that is a FIFO.
    ASSERT_EQ(::mkfifo((dir.world / "pipe.bin").c_str(), 0600), 0);
    auto buf = importMesh(dir.inWorld("pipe.gltf", gltfWithBuffer("pipe.bin")));
    ASSERT_FALSE(buf);
    EXPECT_NE(buf.error().message.find("FIFO"), std::string::npos) << buf.error().message;
}

TEST(MeshImport, PlyHeaderCountsAreCheckedBeforeAssimpAllocates) {
    // 2e9 vertices claimed by a 150-byte file: std::bad_alloc inside assimp without the check.
    const std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\n"
                            "property float x\nproperty float y\nproperty float z\n"
                            "end_header\n" +
                            std::string(36, '\0');
    auto mem = importMeshFromMemory(ply, "ply");
    ASSERT_FALSE(mem);
    EXPECT_NE(mem.error().message.find("PLY header declares 2000000000 vertices"),
              std::string::npos)
        << mem.error().message;
    EXPECT_EQ(mem.error().message.find("bad_alloc"), std::string::npos) << mem.error().message;
    TempDir dir;
    auto file = importMesh(dir.write("huge.ply", ply));
    ASSERT_FALSE(file);
    EXPECT_NE(file.error().message.find("PLY header declares"), std::string::npos)
        << file.error().message;
    // Within the limits but beyond the file: every element needs a byte at least.
    const std::string faces = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                              "property float y\nproperty float z\nelement face 900000\n"
                              "property list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    auto truncated = importMeshFromMemory(faces, "ply");
    ASSERT_FALSE(truncated);
    EXPECT_NE(truncated.error().message.find("but the file has only"), std::string::npos)
        << truncated.error().message;
}

} // namespace
} // namespace ts::geometry
