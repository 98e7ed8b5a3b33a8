// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/camera.h"

namespace ts::render {
namespace {

Eigen::Vector3d project(const Camera& c, const Eigen::Vector3d& p, double aspect) {
    const Eigen::Vector4d clip = c.projection(aspect) * c.view() * p.homogeneous();
    return clip.head<3>() / clip.w();
}

TEST(Camera, ViewPutsEyeAtOriginLookingDownMinusZ) {
    Camera c;
    c.target = {1, 2, 0.5};
    c.distance = 3;
    c.yaw = 0.7;
    c.pitch = 0.4;
    const Eigen::Matrix4d v = c.view();
    EXPECT_LT((v * c.eye().homogeneous()).head<3>().norm(), 1e-12);
    const Eigen::Vector3d t = (v * c.target.homogeneous()).head<3>();
    EXPECT_NEAR(t.x(), 0.0, 1e-12);
    EXPECT_NEAR(t.y(), 0.0, 1e-12);
    EXPECT_NEAR(t.z(), -3.0, 1e-12);
    // Right-handed orthonormal frame, with up on the side of world +z.
    EXPECT_NEAR(c.right().cross(c.up()).dot(-c.forward()), 1.0, 1e-12);
    EXPECT_GT(c.up().z(), 0.0);
}

TEST(Camera, TopViewIsWellDefined) {
    Camera c;
    setView(c, NamedView::Top,
            Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1)), 1.0);
    EXPECT_NEAR(c.forward().z(), -1.0, 1e-9);
    EXPECT_TRUE(c.view().allFinite());
    // World +x points right, +y up on screen.
    EXPECT_NEAR(c.right().x(), 1.0, 1e-9);
    EXPECT_NEAR(c.up().y(), 1.0, 1e-9);
}

TEST(Camera, FitKeepsTheWholeBoxInView) {
    const Eigen::AlignedBox3d box(Eigen::Vector3d(-2, -0.5, 0), Eigen::Vector3d(3, 1.5, 2));
    for (NamedView v : {NamedView::Iso, NamedView::Top, NamedView::Front, NamedView::Side})
        for (double aspect : {0.5, 1.0, 16.0 / 9.0}) {
            Camera c;
            setView(c, v, box, aspect);
            for (int i = 0; i < 8; ++i) {
                const Eigen::Vector3d p =
                    project(c, box.corner(Eigen::AlignedBox3d::CornerType(i)), aspect);
                EXPECT_LE(std::abs(p.x()), 1.0) << toString(v) << " aspect " << aspect;
                EXPECT_LE(std::abs(p.y()), 1.0) << toString(v) << " aspect " << aspect;
                EXPECT_GT(p.z(), -1.0);
                EXPECT_LT(p.z(), 1.0);
            }
        }
}

TEST(Camera, PixelRayThroughCentreIsForwardAndMatchesProjection) {
    Camera c;
    c.yaw = 1.1;
    c.pitch = 0.3;
    const Ray centre = pixelRay(c, 320, 240, 640, 480);
    EXPECT_LT((centre.direction - c.forward()).norm(), 1e-12);
    // A point along the ray through pixel (100, 50) projects back to that pixel.
    const Ray r = pixelRay(c, 100, 50, 640, 480);
    const Eigen::Vector3d ndc = project(c, r.origin + 2.5 * r.direction, 640.0 / 480.0);
    EXPECT_NEAR((ndc.x() * 0.5 + 0.5) * 640, 100, 1e-6);
    EXPECT_NEAR((0.5 - ndc.y() * 0.5) * 480, 50, 1e-6);
}

TEST(Camera, PanMovesThePointUnderTheCursorWithIt) {
    Camera c;
    const Eigen::Vector3d before = c.target;
    pan(c, 50, 0, 480);
    // The old target moved 50 pixels to the right on screen.
    const Eigen::Vector3d ndc = project(c, before, 1.0);
    EXPECT_NEAR(ndc.x() * 240, 50, 1e-6);
    EXPECT_NEAR(ndc.y(), 0, 1e-9);
}

TEST(Camera, OrbitClampsPitchAndZoomClampsDistance) {
    Camera c;
    orbit(c, 0.5, 10.0);
    EXPECT_NEAR(c.pitch, std::numbers::pi / 2, 1e-12);
    const double d = c.distance;
    zoom(c, 0.5);
    EXPECT_NEAR(c.distance, d * 0.5, 1e-12);
    zoom(c, 1e-9);
    EXPECT_GE(c.distance, 0.05);
    zoom(c, -1.0); // ignored
    EXPECT_GE(c.distance, 0.05);
}

TEST(Camera, NamedViewsParse) {
    EXPECT_EQ(parseNamedView("iso"), NamedView::Iso);
    EXPECT_EQ(parseNamedView("top"), NamedView::Top);
    EXPECT_EQ(parseNamedView("front"), NamedView::Front);
    EXPECT_FALSE(parseNamedView("diagonal").has_value());
}

} // namespace
} // namespace ts::render
