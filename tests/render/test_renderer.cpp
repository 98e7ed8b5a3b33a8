// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/demo_scene.h"
#include "render/gl_functions.h"
#include "render_fixture.h"

namespace ts::render {
namespace {

using testing::OffscreenRenderer;

/// A red cube on the floor seen from above-front, no overlays.
DrawData cubeScene() {
    DrawData d;
    DrawItem cube;
    cube.shape = Shape::box(0.4, 0.4, 0.4);
    cube.world_T_shape.translation() = Eigen::Vector3d(0, 0, 0.2);
    cube.color = {0.9f, 0.1f, 0.1f, 1.0f};
    cube.entityId = 7;
    d.items.push_back(cube);
    d.camera.target = {0, 0, 0.2};
    d.camera.distance = 2.5;
    d.camera.yaw = -1.2;
    d.camera.pitch = 0.6;
    return d;
}

int countPixels(const Image& img, auto predicate) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (predicate(img.at(x, y))) ++n;
    return n;
}

TEST(Renderer, ContextIsCoreProfile33OrNewer) {
    TS_REQUIRE_GL(gl);
    const std::string desc = gl->context->description();
    std::printf("off-screen context: %s\n", desc.c_str());
    // The version string, "renderer / 4.5 (Core Profile) Mesa 22.3.6": major.minor first.
    const auto slash = desc.find(" / ");
    ASSERT_NE(slash, std::string::npos) << desc;
    int major = 0, minor = 0;
    ASSERT_EQ(std::sscanf(desc.c_str() + slash + 3, "%d.%d", &major, &minor), 2) << desc;
    EXPECT_GE(major * 10 + minor, 33) << desc;
    // The same from the context itself, and the profile bit (a compatibility context would
    // let the renderer use calls a core-only driver lacks).
    auto fns = loadGlFunctions(OffscreenContext::loader());
    ASSERT_TRUE(fns) << fns.error().format();
    GLint queriedMajor = 0, queriedMinor = 0, profile = 0;
    fns->GetIntegerv(GL_MAJOR_VERSION, &queriedMajor);
    fns->GetIntegerv(GL_MINOR_VERSION, &queriedMinor);
    fns->GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    EXPECT_EQ(queriedMajor, major);
    EXPECT_EQ(queriedMinor, minor);
    EXPECT_GE(queriedMajor * 10 + queriedMinor, 33);
    EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0) << "not a core profile: " << desc;
}

TEST(Renderer, SameInputRendersIdenticallyTwice) {
    TS_REQUIRE_GL(gl);
    const DrawData d = demoDrawData();
    const Image a = gl->render(d, 320, 180);
    const Image b = gl->render(d, 320, 180);
    EXPECT_EQ(a, b);
    // An unrelated frame in between (other size, other data) changes nothing either.
    (void)gl->render(cubeScene(), 200, 100);
    const Image c = gl->render(d, 320, 180);
    EXPECT_EQ(a, c);
}

TEST(Renderer, CubeIsRedInTheMiddleAndBackgroundIsNot) {
    TS_REQUIRE_GL(gl);
    const Image img = gl->render(cubeScene(), 160, 120);
    const std::uint8_t* centre = img.at(80, 60);
    EXPECT_GT(centre[0], 2 * centre[1]) << int(centre[0]) << "," << int(centre[1]);
    EXPECT_GT(centre[0], 2 * centre[2]);
    const std::uint8_t* corner = img.at(2, 2);
    EXPECT_LT(std::abs(int(corner[0]) - int(corner[2])), 60); // sky: not red
    EXPECT_EQ(centre[3], 255);
}

TEST(Renderer, ShadowDarkensTheFloorBesideTheCube) {
    TS_REQUIRE_GL(gl);
    DrawData lit = cubeScene();
    lit.lighting.towardsLight = {1.0, 0.0, 1.0}; // the shadow falls towards -x
    lit.camera.yaw = -std::acos(0.0);            // looking along +y: -x is on the left
    lit.grid.visible = true;
    DrawData unlit = lit;
    unlit.lighting.shadows = false;
    const Image a = gl->render(lit, 200, 150);
    const Image b = gl->render(unlit, 200, 150);
    // Sum brightness over the whole image: the shadowed frame is darker.
    long sa = 0, sb = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        sa += a.pixels[i] + a.pixels[i + 1] + a.pixels[i + 2];
        sb += b.pixels[i] + b.pixels[i + 1] + b.pixels[i + 2];
    }
    EXPECT_LT(sa, sb - 200 * 20);
}

TEST(Renderer, PickReturnsTheEntityAndAPointOnItsSurface) {
    TS_REQUIRE_GL(gl);
    DrawData d = cubeScene();
    d.camera.pitch = 1.5707963; // top view: the centre pixel looks at the top face
    d.camera.yaw = -1.5707963;
    const auto hit = gl->renderer->pick(d, 160, 120, 80, 60);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(hit->entityId, 7u);
    EXPECT_FALSE(hit->floor);
    EXPECT_NEAR(hit->point.z(), 0.4, 2e-3);
    EXPECT_NEAR(hit->point.x(), 0.0, 0.02);
    EXPECT_NEAR(hit->point.y(), 0.0, 0.02);
    // Off the cube: the floor, at z = 0, where the pixel's ray meets it.
    const auto floor = gl->renderer->pick(d, 160, 120, 10, 10);
    ASSERT_TRUE(floor.has_value());
    EXPECT_TRUE(floor->floor);
    EXPECT_EQ(floor->entityId, 0u);
    EXPECT_NEAR(floor->point.z(), 0.0, 2e-3);
    const Ray ray = pixelRay(d.camera, 10.5, 10.5, 160, 120);
    const double t = -ray.origin.z() / ray.direction.z();
    EXPECT_LT((ray.origin + t * ray.direction - floor->point).norm(), 0.02);
    // Out of range and sky.
    EXPECT_FALSE(gl->renderer->pick(d, 160, 120, -1, 5).has_value());
    EXPECT_FALSE(gl->renderer->pick(d, 160, 120, 160, 5).has_value());
    DrawData sky = cubeScene();
    sky.grid.visible = false;
    EXPECT_FALSE(gl->renderer->pick(sky, 160, 120, 2, 2).has_value());
    // Items flagged kNoPick are transparent to picking.
    DrawData nopick = d;
    nopick.items[0].flags |= kNoPick;
    const auto through = gl->renderer->pick(nopick, 160, 120, 80, 60);
    ASSERT_TRUE(through.has_value());
    EXPECT_TRUE(through->floor);
}

TEST(Renderer, PickAgreesWithAFullIdRenderOfTheDemoScene) {
    TS_REQUIRE_GL(gl);
    const DrawData d = demoDrawData(false);
    // The robot stand-in's torso and the table top, by projecting their centres.
    for (const auto& [id, point] : std::vector<std::pair<std::uint32_t, Eigen::Vector3d>>{
             {100u, Eigen::Vector3d(0.15, -0.2, 0.65)}, {1u, Eigen::Vector3d(1.6, 0.3, 0.75)}}) {
        const Eigen::Vector4d clip =
            d.camera.projection(320.0 / 180.0) * d.camera.view() * point.homogeneous();
        const int px = int((clip.x() / clip.w() * 0.5 + 0.5) * 320);
        const int py = int((0.5 - clip.y() / clip.w() * 0.5) * 180);
        const auto hit = gl->renderer->pick(d, 320, 180, px, py);
        ASSERT_TRUE(hit.has_value());
        EXPECT_EQ(hit->entityId, id) << "at pixel " << px << "," << py;
    }
}

TEST(Renderer, SelectionDrawsAnOutlineInTheSelectionColour) {
    TS_REQUIRE_GL(gl);
    DrawData d = cubeScene();
    d.items[0].color = {0.3f, 0.3f, 0.9f, 1.0f};
    d.selectionColor = {0.0f, 1.0f, 0.0f, 1.0f};
    auto green = [](const std::uint8_t* p) { return p[1] > 200 && p[0] < 60 && p[2] < 60; };
    EXPECT_EQ(countPixels(gl->render(d, 160, 120), green), 0);
    d.items[0].flags |= kSelected;
    EXPECT_GT(countPixels(gl->render(d, 160, 120), green), 40);
}

TEST(Renderer, GhostBlendsWithWhatIsBehindIt) {
    TS_REQUIRE_GL(gl);
    DrawData d = cubeScene();
    d.grid.visible = false;
    d.backgroundTop = d.backgroundBottom = {1, 1, 1, 1};
    d.items[0].color = {0.0f, 0.0f, 1.0f, 1.0f};
    const Image solid = gl->render(d, 160, 120);
    d.items[0].flags |= kGhost;
    const Image ghost = gl->render(d, 160, 120);
    const std::uint8_t* s = solid.at(80, 60);
    const std::uint8_t* g = ghost.at(80, 60);
    // Over white, a ghost is lighter than the solid item but still bluish.
    EXPECT_GT(int(g[0]), int(s[0]) + 60);
    EXPECT_GT(int(g[2]), int(g[0]));
}

TEST(Renderer, PolylinesArrowsLabelsAndSurfacesReachThePixels) {
    TS_REQUIRE_GL(gl);
    DrawData d;
    d.grid.visible = false;
    d.backgroundTop = d.backgroundBottom = {1, 1, 1, 1};
    d.camera.target = {0, 0, 0};
    d.camera.distance = 3;
    d.camera.pitch = 1.5707963;
    d.camera.yaw = -1.5707963;
    Polyline pl;
    pl.points = {{-1, -0.5, 0}, {1, -0.5, 0}};
    pl.color = {1, 0, 0, 1};
    d.polylines.push_back(pl);
    const Image lineOnly = gl->render(d, 200, 200);
    auto red = [](const std::uint8_t* p) { return p[0] > 200 && p[1] < 80 && p[2] < 80; };
    EXPECT_GT(countPixels(lineOnly, red), 100);
    Label label;
    label.position = {0, 0.5, 0};
    label.text = "c1";
    label.color = {0, 0, 0, 1};
    d.labels.push_back(label);
    auto black = [](const std::uint8_t* p) { return p[0] < 40 && p[1] < 40 && p[2] < 40; };
    EXPECT_EQ(countPixels(lineOnly, black), 0);
    const Image withLabel = gl->render(d, 200, 200);
    EXPECT_GT(countPixels(withLabel, black), 10);
    SurfaceHighlight s;
    s.size = {0.5, 0.5};
    s.color = {0, 0.8f, 0, 0.5f};
    d.surfaces.push_back(s);
    auto greenish = [](const std::uint8_t* p) { return p[1] > p[0] + 40 && p[1] > p[2] + 40; };
    EXPECT_GT(countPixels(gl->render(d, 200, 200), greenish), 500);
    Arrow a;
    a.from = {-0.5, 0.3, 0};
    a.to = {0.5, 0.3, 0};
    a.color = {0, 0, 1, 1};
    a.label = "block a b";
    d.arrows.push_back(a);
    auto blue = [](const std::uint8_t* p) { return p[2] > 200 && p[0] < 90 && p[1] < 90; };
    EXPECT_GT(countPixels(gl->render(d, 200, 200), blue), 50);
}

TEST(Renderer, MeshesAreCachedByIdentityAndEvicted) {
    TS_REQUIRE_GL(gl);
    auto mesh = std::make_shared<MeshData>();
    mesh->positions = {{0, 0, 0}, {0.3f, 0, 0}, {0, 0.3f, 0}, {0, 0, 0.3f}};
    mesh->indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    DrawData d = cubeScene();
    for (int i = 0; i < 5; ++i)
        d.items.push_back({Shape::fromMesh(mesh),
                           Eigen::Isometry3d(Eigen::Translation3d(0.5 * i, 0.6, 0)),
                           {0.5f, 0.5f, 0.5f, 1},
                           0,
                           0});
    gl->renderer->evictUnusedMeshes(0);
    (void)gl->render(d, 64, 64);
    const std::size_t cached = gl->renderer->lastStats().cachedMeshes;
    EXPECT_GE(cached, 1u);
    (void)gl->render(d, 64, 64);
    EXPECT_EQ(gl->renderer->lastStats().cachedMeshes, cached);
    (void)gl->render(cubeScene(), 64, 64);
    gl->renderer->evictUnusedMeshes(0);
    (void)gl->render(cubeScene(), 64, 64);
    EXPECT_EQ(gl->renderer->lastStats().cachedMeshes, 0u);
}

TEST(Renderer, BadMeshesAndEmptyDataDoNotCrash) {
    TS_REQUIRE_GL(gl);
    DrawData d;
    auto bad = std::make_shared<MeshData>();
    bad->positions = {{0, 0, 0}};
    bad->indices = {0, 5, 9};
    d.items.push_back({Shape::fromMesh(bad), Eigen::Isometry3d::Identity(), {}, 1, 0});
    d.items.push_back({Shape::fromMesh(nullptr), Eigen::Isometry3d::Identity(), {}, 2, 0});
    d.items.push_back({Shape::box(0, 0, 0), Eigen::Isometry3d::Identity(), {}, 3, 0});
    d.polylines.push_back(Polyline{});
    d.labels.push_back(Label{{0, 0, 0}, "\x01\xff", {}, {}});
    const Image img = gl->render(d, 32, 32);
    EXPECT_EQ(img.width, 32);
    (void)gl->renderer->pick(d, 32, 32, 16, 16);
}

} // namespace
} // namespace ts::render

// Mesa's llvmpipe keeps compiled shader code and driver state for the life of the process;
// LeakSanitizer (CI's sanitizer run) would report those as leaks of this test.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libOSMesa\nleak:libLLVM\nleak:libgallium\nleak:swrast_dri\nleak:libglapi\n";
}
