// SPDX-License-Identifier: Apache-2.0
#include "render/tessellate.h"

#include <cmath>
#include <numbers>

namespace ts::render {
namespace {

constexpr double kTau = 2.0 * std::numbers::pi;

std::uint32_t addVertex(TriMesh& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    const auto index = std::uint32_t(m.vertexCount());
    m.vertices.insert(m.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    return index;
}

void addTriangle(TriMesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    m.indices.insert(m.indices.end(), {a, b, c});
}

/// A disc at height z facing +z (up = true) or -z.
void addDisc(TriMesh& m, float radius, float z, bool up, int slices) {
    const Eigen::Vector3f n(0.f, 0.f, up ? 1.f : -1.f);
    const std::uint32_t centre = addVertex(m, {0.f, 0.f, z}, n);
    const std::uint32_t first = std::uint32_t(m.vertexCount());
    for (int i = 0; i <= slices; ++i) {
        const double a = kTau * double(i) / double(slices);
        addVertex(m, {radius * float(std::cos(a)), radius * float(std::sin(a)), z}, n);
    }
    for (int i = 0; i < slices; ++i) {
        const std::uint32_t a = first + std::uint32_t(i);
        if (up)
            addTriangle(m, centre, a, a + 1);
        else
            addTriangle(m, centre, a + 1, a);
    }
}

} // namespace

TriMesh unitBox() {
    TriMesh m;
    // Each face: normal axis, and two in-plane axes u, v with u x v = normal.
    const Eigen::Vector3f axes[3] = {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(),
                                     Eigen::Vector3f::UnitZ()};
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {1.f, -1.f}) {
            const Eigen::Vector3f n = axes[axis] * sign;
            const Eigen::Vector3f u = axes[(axis + 1) % 3];
            const Eigen::Vector3f v = n.cross(u);
            const Eigen::Vector3f c = n * 0.5f;
            const std::uint32_t a = addVertex(m, c - 0.5f * u - 0.5f * v, n);
            const std::uint32_t b = addVertex(m, c + 0.5f * u - 0.5f * v, n);
            const std::uint32_t d = addVertex(m, c + 0.5f * u + 0.5f * v, n);
            const std::uint32_t e = addVertex(m, c - 0.5f * u + 0.5f * v, n);
            addTriangle(m, a, b, d);
            addTriangle(m, a, d, e);
        }
    }
    return m;
}

TriMesh unitSphere(int slices, int stacks) {
    TriMesh m;
    for (int j = 0; j <= stacks; ++j) {
        const double phi = std::numbers::pi * double(j) / double(stacks); // from +z down
        for (int i = 0; i <= slices; ++i) {
            const double theta = kTau * double(i) / double(slices);
            const Eigen::Vector3f p(float(std::sin(phi) * std::cos(theta)),
                                    float(std::sin(phi) * std::sin(theta)), float(std::cos(phi)));
            addVertex(m, p, p);
        }
    }
    const auto row = std::uint32_t(slices + 1);
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = std::uint32_t(j) * row + std::uint32_t(i);
            const std::uint32_t b = a + row;
            if (j != 0) addTriangle(m, a, b, a + 1);
            if (j != stacks - 1) addTriangle(m, a + 1, b, b + 1);
        }
    return m;
}

TriMesh unitCylinder(int slices) {
    TriMesh m;
    const std::uint32_t first = std::uint32_t(m.vertexCount());
    for (int i = 0; i <= slices; ++i) {
        const double a = kTau * double(i) / double(slices);
        const Eigen::Vector3f n(float(std::cos(a)), float(std::sin(a)), 0.f);
        addVertex(m, {n.x(), n.y(), -0.5f}, n);
        addVertex(m, {n.x(), n.y(), 0.5f}, n);
    }
    for (int i = 0; i < slices; ++i) {
        const std::uint32_t a = first + std::uint32_t(2 * i);
        addTriangle(m, a, a + 2, a + 1);
        addTriangle(m, a + 1, a + 2, a + 3);
    }
    addDisc(m, 1.f, 0.5f, true, slices);
    addDisc(m, 1.f, -0.5f, false, slices);
    return m;
}

TriMesh unitCone(int slices) {
    TriMesh m;
    // Side normals tilt up by the half-angle: for radius 1 and height 1, (cos a, sin a, 1)/sqrt2.
    const float k = float(1.0 / std::sqrt(2.0));
    for (int i = 0; i < slices; ++i) {
        const double a0 = kTau * double(i) / double(slices);
        const double a1 = kTau * double(i + 1) / double(slices);
        const double am = 0.5 * (a0 + a1);
        const Eigen::Vector3f n0(float(std::cos(a0)) * k, float(std::sin(a0)) * k, k);
        const Eigen::Vector3f n1(float(std::cos(a1)) * k, float(std::sin(a1)) * k, k);
        const Eigen::Vector3f nm(float(std::cos(am)) * k, float(std::sin(am)) * k, k);
        const std::uint32_t b0 = addVertex(m, {float(std::cos(a0)), float(std::sin(a0)), 0.f}, n0);
        const std::uint32_t b1 = addVertex(m, {float(std::cos(a1)), float(std::sin(a1)), 0.f}, n1);
        const std::uint32_t apex = addVertex(m, {0.f, 0.f, 1.f}, nm);
        addTriangle(m, b0, b1, apex);
    }
    addDisc(m, 1.f, 0.f, false, slices);
    return m;
}

TriMesh capsule(double radius, double length, int slices, int stacks) {
    TriMesh m;
    const double half = 0.5 * std::max(length, 0.0);
    // Rings from the top pole to the bottom pole: 2 * (stacks + 1) of them, the straight part
    // joining the two equators.
    std::vector<std::pair<double, double>> rings; // (phi, z offset)
    for (int j = 0; j <= stacks; ++j)
        rings.emplace_back(0.5 * std::numbers::pi * double(j) / double(stacks), half);
    for (int j = 0; j <= stacks; ++j)
        rings.emplace_back(0.5 * std::numbers::pi * (1.0 + double(j) / double(stacks)), -half);
    for (const auto& [phi, offset] : rings)
        for (int i = 0; i <= slices; ++i) {
            const double theta = kTau * double(i) / double(slices);
            const Eigen::Vector3f n(float(std::sin(phi) * std::cos(theta)),
                                    float(std::sin(phi) * std::sin(theta)), float(std::cos(phi)));
            const Eigen::Vector3f p = n * float(radius) + Eigen::Vector3f(0.f, 0.f, float(offset));
            addVertex(m, p, n);
        }
    const auto row = std::uint32_t(slices + 1);
    const auto ringCount = int(rings.size());
    for (int j = 0; j + 1 < ringCount; ++j)
        for (int i = 0; i < slices; ++i) {
            const std::uint32_t a = std::uint32_t(j) * row + std::uint32_t(i);
            const std::uint32_t b = a + row;
            if (j != 0) addTriangle(m, a, b, a + 1);
            if (j + 2 != ringCount) addTriangle(m, a + 1, b, b + 1);
        }
    return m;
}

TriMesh fromMeshData(const MeshData& mesh) {
    TriMesh m;
    const std::size_t n = mesh.positions.size();
    if (n == 0 || mesh.indices.size() % 3 != 0) return m;
    for (std::uint32_t i : mesh.indices)
        if (i >= n) return m;
    std::vector<Eigen::Vector3f> normals;
    if (mesh.normals.size() == n) {
        normals = mesh.normals;
    } else {
        normals.assign(n, Eigen::Vector3f::Zero());
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const auto a = mesh.indices[t];
            const auto b = mesh.indices[t + 1];
            const auto c = mesh.indices[t + 2];
            // Unnormalised cross product: weights each face by its area.
            const Eigen::Vector3f fn = (mesh.positions[b] - mesh.positions[a])
                                           .cross(mesh.positions[c] - mesh.positions[a]);
            normals[a] += fn;
            normals[b] += fn;
            normals[c] += fn;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::Vector3f nn = normals[i];
        const float len = nn.norm();
        nn = len > 1e-12f && std::isfinite(len) ? Eigen::Vector3f(nn / len)
                                                : Eigen::Vector3f::UnitZ();
        addVertex(m, mesh.positions[i], nn);
    }
    m.indices = mesh.indices;
    return m;
}

} // namespace ts::render
