// SPDX-License-Identifier: Apache-2.0
#include <filesystem>
#include <fstream>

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

} // namespace
} // namespace ts::geometry
