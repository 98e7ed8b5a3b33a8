// SPDX-License-Identifier: Apache-2.0
// `tamp render WORLD --out FILE.png`: a world (or one moment of a recorded run) rendered
// off-screen with OSMesa and written as a PNG.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"
#include "render_common.h"
#include "robot_args.h"

#include "core/stopwatch.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"
#include "render/scene_draw.h"
#include "tamp/execution_record.h"
#include "tamp/replay.h"
#include "world/world_file.h"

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

render::DrawData worldDrawData(const world::WorldDocument& doc, const robot::RobotModel* model,
                               const tamp::ExecutionRecord* record, double t, double aspect,
                               const WorldRenderOptions& options, int* unknownItems) {
    std::optional<tamp::ReplayState> moment;
    if (record && model) moment = tamp::replayAt(*record, doc.scene, doc.robot, model, t);
    if (unknownItems) *unknownItems = moment ? moment->unknownItems : 0;
    const world::Scene& scene = moment ? moment->scene : doc.scene;
    render::SceneDrawOptions sceneOptions;
    sceneOptions.labelItems = options.labels;
    render::DrawData data;
    render::addScene(data, scene, sceneOptions);
    if (options.withRobot && model)
        render::addRobot(data, *model,
                         moment ? moment->q : render::startConfiguration(*model, doc.robot));
    if (moment) {
        // The run's base path and the block facts learned by t.
        render::addBasePath(data, tamp::recordBasePath(*record));
        for (const auto& [blocker, blocked] : moment->blocks)
            render::addBlockArrow(data, scene, blocker, blocked);
    }
    data.lighting.shadows = options.shadows;
    data.grid.visible = options.grid;
    render::setView(data.camera, options.view, render::framingPoints(data), aspect);
    return data;
}

namespace {

constexpr const char* kCommand = "render";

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
        const double end = tamp::recordEnd(*r);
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
        auto m = robotFor(args, &*doc);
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
    for (auto& o : robotOptions())
        spec.options.push_back(std::move(o));
    spec.run = run;
    return spec;
}

} // namespace ts::cli
