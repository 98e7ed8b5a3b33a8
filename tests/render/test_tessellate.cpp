// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/tessellate.h"

namespace ts::render {
namespace {

/// Signed volume by the divergence theorem: positive for a closed mesh wound outward.
double signedVolume(const TriMesh& m) {
    double v = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const Eigen::Vector3d a = m.position(m.indices[t]).cast<double>();
        const Eigen::Vector3d b = m.position(m.indices[t + 1]).cast<double>();
        const Eigen::Vector3d c = m.position(m.indices[t + 2]).cast<double>();
        v += a.dot(b.cross(c)) / 6.0;
    }
    return v;
}

/// Every face's geometric normal agrees with its vertex normals.
void expectNormalsAgreeWithWinding(const TriMesh& m) {
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const auto i = m.indices[t], j = m.indices[t + 1], k = m.indices[t + 2];
        const Eigen::Vector3f fn =
            (m.position(j) - m.position(i)).cross(m.position(k) - m.position(i));
        if (fn.norm() < 1e-9f) continue;
        const Eigen::Vector3f avg = m.normal(i) + m.normal(j) + m.normal(k);
        EXPECT_GT(fn.dot(avg), 0.0f) << "triangle " << t / 3;
    }
    for (std::size_t i = 0; i < m.vertexCount(); ++i)
        EXPECT_NEAR(m.normal(i).norm(), 1.0f, 1e-5f);
}

TEST(Tessellate, BoxIsAUnitCube) {
    const TriMesh m = unitBox();
    EXPECT_EQ(m.indices.size(), 36u);
    EXPECT_NEAR(signedVolume(m), 1.0, 1e-9);
    expectNormalsAgreeWithWinding(m);
}

TEST(Tessellate, SphereCylinderConeCapsuleVolumesConverge) {
    const double pi = std::numbers::pi;
    // Inscribed polyhedra: slightly below the exact volume, within a few percent.
    EXPECT_NEAR(signedVolume(unitSphere(48, 24)), 4.0 / 3.0 * pi, 0.03 * 4.0 / 3.0 * pi);
    EXPECT_NEAR(signedVolume(unitCylinder(48)), pi, 0.01 * pi);
    EXPECT_NEAR(signedVolume(unitCone(48)), pi / 3.0, 0.01 * pi / 3.0);
    const double r = 0.05, l = 0.3;
    EXPECT_NEAR(signedVolume(capsule(r, l, 48, 12)), pi * r * r * l + 4.0 / 3.0 * pi * r * r * r,
                0.03 * (pi * r * r * l));
    for (const TriMesh& m : {unitSphere(), unitCylinder(), unitCone(), capsule(r, l)})
        expectNormalsAgreeWithWinding(m);
}

TEST(Tessellate, SphereVerticesLieOnTheSphere) {
    const TriMesh m = unitSphere();
    for (std::size_t i = 0; i < m.vertexCount(); ++i)
        EXPECT_NEAR(m.position(i).norm(), 1.0f, 1e-5f);
}

TEST(Tessellate, MeshDataGetsSmoothNormalsAndBadIndicesAreRejected) {
    MeshData tetra;
    tetra.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tetra.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    const TriMesh m = fromMeshData(tetra);
    EXPECT_NEAR(signedVolume(m), 1.0 / 6.0, 1e-9);
    expectNormalsAgreeWithWinding(m);
    MeshData bad = tetra;
    bad.indices.push_back(99);
    bad.indices.push_back(0);
    bad.indices.push_back(1);
    EXPECT_TRUE(fromMeshData(bad).indices.empty());
    MeshData ragged = tetra;
    ragged.indices.pop_back();
    EXPECT_TRUE(fromMeshData(ragged).indices.empty());
}

} // namespace
} // namespace ts::render
