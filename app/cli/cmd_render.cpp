// SPDX-License-Identifier: Apache-2.0
// `tamp render WORLD --out FILE.png`: a world (or one moment of a recorded run) rendered
// off-screen with OSMesa and written as a PNG.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "cli.h"
#include "render_common.h"

#if defined(TS_RENDER_HAS_SCENE)
#include "core/stopwatch.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"
#include "render/scene_draw.h"
#include "robot/tiago.h"
#include "tamp/execution_record.h"
#include "tamp/symbolic_state.h"
#include "world/pddl_names.h"
#include "world/world_file.h"
#endif

namespace ts::cli {

std::optional<std::pair<int, int>> parseImageSize(const std::string& command,
                                                  const std::string& text) {
    constexpr int kMin = 16;
    constexpr int kMax = 8192;
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 ||
        text.find_first_of("+-") != std::string::npos) {
        std::fprintf(stderr, "tamp %s: --size expects WIDTHxHEIGHT (e.g. 1280x720), got '%s'\n",
                     command.c_str(), text.c_str());
        return std::nullopt;
    }
    if (w < kMin || h < kMin || w > kMax || h > kMax) {
        std::fprintf(stderr, "tamp %s: --size %s is out of range (each side %d..%d pixels)\n",
                     command.c_str(), text.c_str(), kMin, kMax);
        return std::nullopt;
    }
    return std::pair{w, h};
}

#if defined(TS_RENDER_HAS_SCENE)
namespace {

constexpr const char* kCommand = "render";

/// Linear interpolation of samples at t, clamped to the first and last sample.
template <typename Get> auto sampleAt(const std::vector<double>& times, double t, Get get) {
    if (t <= times.front()) return get(0, 0, 0.0);
    if (t >= times.back()) return get(times.size() - 1, times.size() - 1, 0.0);
    const std::size_t j =
        std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const double span = times[j] - times[j - 1];
    return get(j - 1, j, span > 0.0 ? (t - times[j - 1]) / span : 1.0);
}

/// The robot's configuration at time t of a record: every action that started by t applies
/// its base, arm and gripper samples (clamped at its end), on top of the start configuration.
Eigen::VectorXd configurationAt(const tamp::ExecutionRecord& record, const robot::RobotModel& model,
                                const Eigen::VectorXd& q0, double t) {
    Eigen::VectorXd q = q0;
    for (const auto& a : record.trajectories) {
        if (a.startTime > t) break;
        if (!a.base.empty() && a.base.poses.size() == a.base.times.size()) {
            const tamp::BasePose b =
                sampleAt(a.base.times, t, [&](std::size_t i, std::size_t j, double u) {
                    const auto& p = a.base.poses[i];
                    const auto& r = a.base.poses[j];
                    const double dth = std::remainder(r.theta - p.theta, 2.0 * std::numbers::pi);
                    return tamp::BasePose{p.x + u * (r.x - p.x), p.y + u * (r.y - p.y),
                                          p.theta + u * dth};
                });
            robot::tiago::setBase(q, b.x, b.y, b.theta);
        }
        for (const tamp::JointTrajectory* traj : {&a.arm, &a.gripper}) {
            if (traj->empty() || traj->points.size() != traj->times.size()) continue;
            for (std::size_t c = 0; c < traj->jointNames.size(); ++c) {
                const auto qi = model.qIndex(traj->jointNames[c]);
                if (!qi) continue;
                q[*qi] = sampleAt(traj->times, t, [&](std::size_t i, std::size_t j, double u) {
                    const auto& p = traj->points[i];
                    const auto& r = traj->points[j];
                    if (c >= p.size() || c >= r.size()) return q[*qi];
                    return p[c] + u * (r[c] - p[c]);
                });
            }
        }
    }
    return q;
}

/// Places the robot and the items of `scene` as they were at time t of the record, and adds
/// the run's base path and the block facts learned by t. Returns the configuration.
Eigen::VectorXd applyRecord(const tamp::ExecutionRecord& record, const robot::RobotModel& model,
                            world::Scene& scene, const world::RobotStart& start, double t,
                            render::DrawData& overlay, int* unknownItems) {
    // The record names entities by their PDDL symbols, derived as the backend derived them.
    const world::PddlNames symbols(scene);
    auto entity = [&](const std::string& name) {
        const auto id = symbols.entity(name);
        return id && *id != world::kRobotArg ? *id : world::kWorld;
    };
    world::RobotStart s = start;
    s.x = record.initialBase.x;
    s.y = record.initialBase.y;
    s.yaw = record.initialBase.theta;
    const Eigen::VectorXd q0 = render::startConfiguration(model, s);
    const Eigen::VectorXd q = configurationAt(record, model, q0, t);
    auto graspPose = [&](const Eigen::VectorXd& qq) {
        return render::robotFramePoses(model, qq).at(std::size_t(model.graspFrame()));
    };

    std::vector<const tamp::AttachmentEvent*> events;
    for (const auto& a : record.trajectories)
        for (const auto& ev : a.attachments)
            events.push_back(&ev);
    std::ranges::stable_sort(events, {}, [](const auto* e) { return e->time; });
    std::map<world::EntityId, geometry::Pose> placed;  // world poses after release
    std::map<world::EntityId, Eigen::Isometry3d> held; // grasp_T_item
    *unknownItems = 0;
    for (const auto* ev : events) {
        if (ev->time > t) break;
        const world::EntityId id = entity(ev->item);
        if (id == world::kWorld) {
            ++*unknownItems;
            continue;
        }
        const geometry::Pose before = placed.contains(id) ? placed[id] : scene.globalPose(id);
        if (entity(ev->parent) == world::kWorld && model.graspFrame() >= 0) {
            held[id] = graspPose(configurationAt(record, model, q0, ev->time)).inverse() *
                       before.isometry();
            placed.erase(id);
        } else {
            // The event gives the resting centre and yaw; keep the item's tilt and the offset
            // of its origin from its centre, turned by the change of yaw.
            held.erase(id);
            const geometry::Pose initial = scene.globalPose(id);
            const double dYaw = ev->yaw - initial.yaw();
            const Eigen::AngleAxisd turn(dYaw, Eigen::Vector3d::UnitZ());
            const geometry::Aabb box = scene.worldAabb(id);
            const Eigen::Vector3d offset = box.empty()
                                               ? Eigen::Vector3d::Zero()
                                               : Eigen::Vector3d(initial.position - box.centre());
            placed[id] = geometry::Pose(
                Eigen::Vector3d(ev->position.x, ev->position.y, ev->position.z) + turn * offset,
                (Eigen::Quaterniond(turn) * initial.orientation).normalized());
        }
    }
    if (!held.empty()) {
        const Eigen::Isometry3d grasp = graspPose(q);
        for (const auto& [id, g_T_i] : held)
            placed[id] = geometry::Pose(grasp * g_T_i);
    }
    // Detach every moved item first so that setting one pose never drags another along.
    for (const auto& [id, pose] : placed)
        (void)scene.reparent(id, world::kWorld);
    for (const auto& [id, pose] : placed)
        (void)scene.setGlobalPose(id, pose);

    std::vector<Eigen::Vector3d> path;
    for (const auto& a : record.trajectories)
        for (const auto& p : a.base.poses)
            if (path.empty() || (Eigen::Vector2d(p.x, p.y) - path.back().head<2>()).norm() > 1e-6)
                path.emplace_back(p.x, p.y, p.theta);
    if (path.size() >= 2) render::addBasePath(overlay, path);

    // Facts learned in an iteration are known once its last motion has ended.
    std::map<int, double> iterationEnd;
    for (const auto& a : record.trajectories)
        iterationEnd[a.iteration] = std::max(iterationEnd[a.iteration], a.endTime);
    double known = 0.0;
    std::set<std::pair<world::EntityId, world::EntityId>> blocks;
    for (const auto& it : record.iterations) {
        if (auto e = iterationEnd.find(it.index); e != iterationEnd.end())
            known = std::max(known, e->second);
        if (known > t) break;
        for (const auto& fact : it.learned) {
            if (fact == "(cleared all block facts)") {
                blocks.clear();
                continue;
            }
            const auto atom = tamp::parseAtom(fact);
            if (!atom || atom->predicate != "block" || atom->args.size() < 2) continue;
            const world::EntityId blocker = entity(atom->args[0]), blocked = entity(atom->args[1]);
            if (blocker == world::kWorld || blocked == world::kWorld) continue;
            if (atom->positive)
                blocks.insert({blocker, blocked});
            else
                blocks.erase({blocker, blocked});
        }
    }
    for (const auto& [blocker, blocked] : blocks)
        render::addBlockArrow(overlay, scene, blocker, blocked);
    return q;
}

} // namespace

std::optional<OffscreenRenderer> makeOffscreenRenderer(const std::string& command, int width,
                                                       int height, int samples) {
    auto context = render::OffscreenContext::create(width, height);
    if (!context) {
        std::fprintf(stderr, "tamp %s: cannot create the off-screen OpenGL context: %s\n",
                     command.c_str(), context.error().format().c_str());
        return std::nullopt;
    }
    render::RenderOptions options;
    options.samples = samples;
    auto renderer = render::Renderer::create(render::OffscreenContext::loader(), options);
    if (!renderer) {
        std::fprintf(stderr, "tamp %s: cannot set up the renderer: %s\n", command.c_str(),
                     renderer.error().format().c_str());
        return std::nullopt;
    }
    return OffscreenRenderer{std::move(*context), std::move(*renderer)};
}

double recordEnd(const tamp::ExecutionRecord& record) {
    double end = 0.0;
    for (const auto& a : record.trajectories)
        end = std::max(end, a.endTime);
    return end;
}

render::DrawData worldDrawData(const world::WorldDocument& doc, const robot::RobotModel* model,
                               const tamp::ExecutionRecord* record, double t, double aspect,
                               const WorldRenderOptions& options, int* unknownItems) {
    world::Scene scene = doc.scene;
    render::DrawData overlay;
    Eigen::VectorXd q;
    int unknown = 0;
    if (record && model) {
        q = applyRecord(*record, *model, scene, doc.robot, t, overlay, &unknown);
    } else if (model) {
        q = render::startConfiguration(*model, doc.robot);
    }
    if (unknownItems) *unknownItems = unknown;
    render::SceneDrawOptions sceneOptions;
    sceneOptions.labelItems = options.labels;
    render::DrawData data;
    render::addScene(data, scene, sceneOptions);
    if (options.withRobot && model) render::addRobot(data, *model, q);
    data.polylines = std::move(overlay.polylines);
    data.arrows = std::move(overlay.arrows);
    data.lighting.shadows = options.shadows;
    data.grid.visible = options.grid;
    render::setView(data.camera, options.view, render::framingPoints(data), aspect);
    return data;
}

namespace {

int run(const ParsedArgs& args) {
    const std::string worldPath = args.positional.at(0);
    const auto out = args.value("out");
    if (!out || out->empty()) {
        std::fprintf(stderr, "tamp render: --out FILE.png is required\n");
        return kExitBadInput;
    }
    const auto size = parseImageSize(kCommand, args.valueOr("size", "1280x720"));
    if (!size) return kExitBadInput;
    const auto [width, height] = *size;
    const std::string viewName = args.valueOr("view", "iso");
    const auto view = render::parseNamedView(viewName);
    if (!view) {
        std::fprintf(stderr, "tamp render: --view expects iso, top, front or side, got '%s'\n",
                     viewName.c_str());
        return kExitBadInput;
    }
    const auto samples = args.integer("samples", 4);
    if (!samples) return kExitBadInput;
    if (*samples < 1 || *samples > 16) {
        std::fprintf(stderr, "tamp render: --samples expects 1..16, got %lld\n", *samples);
        return kExitBadInput;
    }
    if (args.has("record") != args.has("time")) {
        std::fprintf(stderr, "tamp render: --record and --time go together\n");
        return kExitBadInput;
    }
    const auto time = args.number("time", 0.0);
    if (!time) return kExitBadInput;
    if (!std::isfinite(*time) || *time < 0.0) {
        std::fprintf(stderr, "tamp render: --time expects a time >= 0 s, got '%s'\n",
                     args.valueOr("time", "").c_str());
        return kExitBadInput;
    }

    auto doc = world::loadWorld(worldPath);
    if (!doc) return reportError(kCommand, doc.error());
    std::optional<tamp::ExecutionRecord> record;
    if (auto recordPath = args.value("record")) {
        auto r = tamp::ExecutionRecord::read(*recordPath);
        if (!r) return reportError(kCommand, r.error());
        const double end = recordEnd(*r);
        if (*time > end + 1e-9) {
            std::fprintf(stderr,
                         "tamp render: --time %g s is past the end of the run in %s (%g s)\n",
                         *time, recordPath->c_str(), end);
            return kExitBadInput;
        }
        record = std::move(*r);
    }
    const bool withRobot = !args.has("no-robot");
    robot::RobotModelPtr model;
    if (withRobot || record) {
        auto m = robot::tiago::loadTiago();
        if (!m) return reportError(kCommand, m.error());
        model = std::move(*m);
    }

    WorldRenderOptions renderOptions;
    renderOptions.withRobot = withRobot;
    renderOptions.labels = args.has("labels");
    renderOptions.shadows = !args.has("no-shadows");
    renderOptions.grid = !args.has("no-grid");
    renderOptions.view = *view;
    int unknown = 0;
    const render::DrawData data =
        worldDrawData(*doc, model.get(), record ? &*record : nullptr, *time, double(width) / height,
                      renderOptions, &unknown);
    if (unknown > 0)
        std::fprintf(stderr,
                     "tamp render: warning: %d attachment event%s name items %s does not have "
                     "(was the record made for another world?)\n",
                     unknown, unknown == 1 ? "" : "s", worldPath.c_str());

    auto target = makeOffscreenRenderer("render", width, height, int(*samples));
    if (!target) return kExitInternal;
    const core::Stopwatch clock;
    target->renderer->render(data, {width, height, 0});
    const render::Image image = target->context->readImage();
    const double ms = 1000.0 * clock.seconds();
    if (auto st = render::writePng(image, *out); !st) return reportError(kCommand, st.error());
    std::printf("wrote %s (%dx%d, %.0f ms)\n", out->c_str(), width, height, ms);
    return kExitOk;
}

} // namespace
#endif

CommandSpec renderCommand() {
    CommandSpec spec;
    spec.name = "render";
    spec.summary = "render a world (or a moment of a run) to PNG off-screen";
    spec.usage = "tamp render WORLD --out FILE.png [options]";
    spec.description =
        "Loads a world file and renders it off-screen (OSMesa, no display needed) with the "
        "TIAGo at its start pose, then writes a PNG. With --record and --time the robot and the "
        "items are shown as they were at that time of a recorded run (tamp solve --record), with "
        "the run's base path and the block facts learned by then. Prints 'wrote FILE (WxH, N "
        "ms)'. Exit 1 on bad input, 70 when no OpenGL context can be created.";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {
        {"out", "FILE.png", "the PNG to write (required)"},
        {"size", "WxH", "image size in pixels (default 1280x720)"},
        {"view", "NAME", "iso, top, front or side (default iso)"},
        {"samples", "N", "multisampling, 1..16 (default 4; 1 = off)"},
        {"labels", "", "a name label above every item"},
        {"no-robot", "", "leave the robot out"},
        {"no-shadows", "", "no shadow map"},
        {"no-grid", "", "no floor grid"},
        {"record", "FILE.json", "an execution record (with --time)"},
        {"time", "T", "seconds into the recorded run (with --record)"},
    };
#if defined(TS_RENDER_HAS_SCENE)
    spec.run = run;
#else
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp render: this build has no renderer (world/robot modules "
                             "missing)\n");
        return int(kExitInternal);
    };
#endif
    return spec;
}

} // namespace ts::cli
