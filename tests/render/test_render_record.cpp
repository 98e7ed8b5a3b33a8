// SPDX-License-Identifier: Apache-2.0
// Moments of a real tabletop solve as golden images: a fixed-seed solve of worlds/tabletop.xml
// gives the execution record; the robot mid-grasp, the item riding in the gripper and the
// final state are drawn with cmd_render's worldDrawData (what `tamp render --record --time`
// draws) at a fixed camera and size and compared with tests/snapshots/record_tabletop_*.png
// under the snapshot suite's tolerance. A second test runs `tamp render --record` itself.
//
// The goldens follow the planner's output: when engine/tamp or worlds/tabletop.xml change the
// trajectories, regenerate them on purpose with TS_UPDATE_SNAPSHOTS=1 (scripts/update-snapshots).

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/image.h"
#include "render_common.h"
#include "render_fixture.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/replay.h"
#include "tamp/solve_request.h"
#include "tamp/task_planner.h"
#include "world/world_file.h"

namespace ts::render {
namespace {

namespace fs = std::filesystem;
using testing::OffscreenRenderer;

constexpr int kWidth = 480;
constexpr int kHeight = 270;
constexpr std::uint64_t kSeed = 1;

std::string worldPath() {
    return std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml";
}

fs::path outputDir() {
    const char* env = std::getenv("TS_SNAPSHOT_OUT");
    return env != nullptr && *env != '\0' ? fs::path(env) : fs::current_path() / "snapshot-output";
}

bool updating() {
    const char* env = std::getenv("TS_UPDATE_SNAPSHOTS");
    return env != nullptr && std::string(env) == "1";
}

/// The fixed-seed solve of tabletop.xml, done once per process.
struct Solved {
    world::WorldDocument doc;
    robot::RobotModelPtr model;
    tamp::SolveResult result;
    std::string why; ///< set when the solve could not run
};

const Solved& solved() {
    static const Solved s = [] {
        Solved out;
        auto doc = world::loadWorld(worldPath());
        if (!doc) {
            out.why = doc.error().format();
            return out;
        }
        out.doc = std::move(*doc);
        auto model = robot::tiago::loadTiago();
        if (!model) {
            out.why = model.error().format();
            return out;
        }
        out.model = *model;
        auto backend = tamp::GeometricBackend::create(out.doc, out.model, kSeed);
        auto planner = tamp::makePddlPlanner();
        auto domain = tamp::loadTiagoDomain();
        auto made = tamp::solveOptions(out.doc, out.doc.goals, out.doc.planner, kSeed);
        if (!backend || !planner || !domain || !made) {
            out.why = !backend  ? backend.error().format()
                      : !domain ? domain.error().format()
                      : !made   ? made.error().format()
                                : "no PDDL planner";
            return out;
        }
        tamp::SolveOptions options = std::move(*made);
        options.timeoutSeconds = 120;
        options.worldName = "tabletop";
        out.result = tamp::solve(**backend, *planner, *domain, options);
        return out;
    }();
    return s;
}

/// The fixed camera of every moment: the world at its start, iso, fitted once.
Camera fixedCamera(const Solved& s) {
    const DrawData start =
        cli::worldDrawData(s.doc, s.model.get(), nullptr, 0.0, double(kWidth) / kHeight);
    return start.camera;
}

/// The three moments: half-way through the pick's motion (before the item is attached), just
/// after the attachment (the item in the gripper, the robot carrying it) and the end.
struct Moment {
    const char* name;
    double time;
};

std::vector<Moment> moments(const world::Scene& scene, const tamp::ExecutionRecord& record) {
    double pickStart = -1, attach = -1;
    for (const auto& a : record.trajectories) {
        for (const auto& ev : a.attachments) {
            // An attachment to something that is no entity is one to the gripper.
            if (attach < 0 && scene.find(ev.parent) == nullptr) {
                attach = ev.time;
                pickStart = a.startTime;
            }
        }
    }
    const double end = tamp::recordEnd(record);
    std::vector<Moment> out;
    if (attach > pickStart && pickStart >= 0) {
        out.push_back({"record_tabletop_mid_grasp", 0.5 * (pickStart + attach)});
        // Carrying: a third of the way from the attachment to the end.
        out.push_back({"record_tabletop_carrying", attach + (end - attach) / 3.0});
    }
    out.push_back({"record_tabletop_final", end});
    return out;
}

TEST(RecordSnapshots, TabletopSolveMomentsMatchGoldens) {
    TS_REQUIRE_GL(gl);
    const Solved& s = solved();
    ASSERT_TRUE(s.why.empty()) << s.why;
    ASSERT_EQ(s.result.status, tamp::SolveStatus::Solved) << s.result.message;
    const auto list = moments(s.doc.scene, s.result.record);
    ASSERT_EQ(list.size(), 3u) << "the tabletop run has no pick with an attachment";
    const Camera camera = fixedCamera(s);
    gl->renderer->setOptions(RenderOptions{});
    const fs::path out = outputDir();
    std::error_code ec;
    fs::create_directories(out, ec);
    for (const Moment& m : list) {
        SCOPED_TRACE(m.name);
        int unknown = 0;
        DrawData data = cli::worldDrawData(s.doc, s.model.get(), &s.result.record, m.time,
                                           double(kWidth) / kHeight, {}, &unknown);
        EXPECT_EQ(unknown, 0);
        data.camera = camera;
        const Image actual = gl->render(data, kWidth, kHeight);
        const fs::path golden =
            fs::path(TS_SOURCE_DIR) / "tests" / "snapshots" / (std::string(m.name) + ".png");
        std::printf("%s at t = %.3f s\n", m.name, m.time);
        if (updating()) {
            ASSERT_TRUE(writePng(actual, golden.string()).has_value());
            std::printf("updated %s\n", golden.c_str());
            continue;
        }
        const fs::path actualPath = out / (std::string(m.name) + ".actual.png");
        auto expected = readPng(golden.string());
        if (!expected) {
            (void)writePng(actual, actualPath.string());
            ADD_FAILURE() << "no golden " << golden << "; the render is in " << actualPath;
            continue;
        }
        const ImageComparison cmp = compareImages(*expected, actual);
        if (!cmp.matches) {
            (void)writePng(actual, actualPath.string());
            if (cmp.sizeMatches)
                (void)writePng(diffImage(*expected, actual),
                               (out / (std::string(m.name) + ".diff.png")).string());
        }
        EXPECT_TRUE(cmp.matches) << cmp.summary() << "\n  golden: " << golden
                                 << "\n  actual: " << actualPath;
    }
}

TEST(RecordSnapshots, MomentsDiffer) {
    TS_REQUIRE_GL(gl);
    const Solved& s = solved();
    ASSERT_TRUE(s.why.empty()) << s.why;
    ASSERT_EQ(s.result.status, tamp::SolveStatus::Solved);
    const Camera camera = fixedCamera(s);
    gl->renderer->setOptions(RenderOptions{});
    std::vector<Image> images;
    for (const Moment& m : moments(s.doc.scene, s.result.record)) {
        DrawData data = cli::worldDrawData(s.doc, s.model.get(), &s.result.record, m.time,
                                           double(kWidth) / kHeight);
        data.camera = camera;
        images.push_back(gl->render(data, kWidth, kHeight));
    }
    for (std::size_t i = 1; i < images.size(); ++i)
        EXPECT_FALSE(compareImages(images[i - 1], images[i]).matches) << "moment " << i;
}

int run(const std::string& command) {
    std::printf("$ %s\n", command.c_str());
    const int rc = std::system(command.c_str());
    return rc == -1 ? -1 : WEXITSTATUS(rc);
}

TEST(RenderCommand, RecordAndTimeRenderTheRecordedMoment) {
    TS_REQUIRE_GL(gl);
    const Solved& s = solved();
    ASSERT_TRUE(s.why.empty()) << s.why;
    ASSERT_EQ(s.result.status, tamp::SolveStatus::Solved);
    const fs::path dir = outputDir() / "render-command";
    std::error_code ec;
    fs::create_directories(dir, ec);
    const fs::path record = dir / "tabletop.json";
    ASSERT_TRUE(s.result.record.write(record.string()).has_value());
    const std::string tamp = TS_TAMP_EXE;
    const std::string world = worldPath();
    const auto list = moments(s.doc.scene, s.result.record);
    ASSERT_FALSE(list.empty());
    const Moment& m = list.front();
    const fs::path png = dir / "moment.png";
    fs::remove(png, ec);
    char time[32];
    std::snprintf(time, sizeof time, "%.6f", m.time);
    ASSERT_EQ(run("'" + tamp + "' render '" + world + "' --record '" + record.string() +
                  "' --time " + time + " --size 480x270 --out '" + png.string() + "'"),
              0);
    auto image = readPng(png.string());
    ASSERT_TRUE(image.has_value()) << image.error().format();
    EXPECT_EQ(image->width, kWidth);
    EXPECT_EQ(image->height, kHeight);
    // The command draws exactly what the library call draws (its camera fitted to the moment).
    gl->renderer->setOptions(RenderOptions{});
    const DrawData data = cli::worldDrawData(s.doc, s.model.get(), &s.result.record, m.time,
                                             double(kWidth) / kHeight);
    const Image expected = gl->render(data, kWidth, kHeight);
    const ImageComparison cmp = compareImages(expected, *image);
    EXPECT_TRUE(cmp.matches) << cmp.summary();
    // ... and differs from the world at its start.
    const fs::path startPng = dir / "start.png";
    ASSERT_EQ(run("'" + tamp + "' render '" + world + "' --size 480x270 --out '" +
                  startPng.string() + "'"),
              0);
    auto start = readPng(startPng.string());
    ASSERT_TRUE(start.has_value());
    EXPECT_FALSE(compareImages(*start, *image).matches);
    // A time past the end of the run, or --time without --record, is bad input.
    EXPECT_EQ(run("'" + tamp + "' render '" + world + "' --record '" + record.string() +
                  "' --time 100000 --out '" + png.string() + "' 2>/dev/null"),
              1);
    EXPECT_EQ(run("'" + tamp + "' render '" + world + "' --time 1 --out '" + png.string() +
                  "' 2>/dev/null"),
              1);
}

} // namespace
} // namespace ts::render
