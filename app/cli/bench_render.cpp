// SPDX-License-Identifier: Apache-2.0
// `tamp bench render`: off-screen frame time of a world with the robot (render, glFinish and
// readback of the colour buffer), and the time of one pick.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"
#include "render_common.h"

#include "core/json.h"
#include "core/paths.h"
#include "core/stopwatch.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"
#include "render/scene_draw.h"
#include "robot/tiago.h"
#include "world/world_file.h"

namespace ts::cli {

namespace {

constexpr const char* kCommand = "bench render";

/// Nearest-rank percentile of sorted values, p in (0, 1].
double percentile(const std::vector<double>& sorted, double p) {
    const auto rank = std::size_t(std::ceil(p * double(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

double median(const std::vector<double>& sorted) {
    const std::size_t n = sorted.size();
    return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

int run(const ParsedArgs& args) {
    const bool json = args.has("json");
    std::string path = args.valueOr("world", "");
    if (path.empty()) path = core::findDataFile("worlds/library.xml");
    if (path.empty()) {
        std::fprintf(stderr, "tamp bench render: worlds/library.xml not found (use --world)\n");
        return kExitBadInput;
    }
    const auto size = parseImageSize(kCommand, args.valueOr("size", "1280x720"));
    if (!size) return kExitBadInput;
    const auto [width, height] = *size;
    const auto frames = args.integer("frames", 30);
    if (!frames) return kExitBadInput;
    if (*frames < 1 || *frames > 100000) {
        std::fprintf(stderr, "tamp bench render: --frames expects 1..100000, got %lld\n", *frames);
        return kExitBadInput;
    }
    const auto samples = args.integer("samples", 4);
    if (!samples) return kExitBadInput;
    if (*samples < 1 || *samples > 16) {
        std::fprintf(stderr, "tamp bench render: --samples expects 1..16, got %lld\n", *samples);
        return kExitBadInput;
    }

    auto doc = world::loadWorld(path);
    if (!doc) return reportError(kCommand, doc.error());
    auto model = robot::tiago::loadTiago();
    if (!model) return reportError(kCommand, model.error());
    const render::DrawData data =
        render::fromWorld(*doc, model->get(), render::NamedView::Iso, double(width) / height);

    auto target = makeOffscreenRenderer("bench render", width, height, int(*samples));
    if (!target) return kExitInternal;
    render::Renderer& r = *target->renderer;
    const core::CancelToken cancel = interruptToken();

    // The first frame uploads the meshes; it is reported on its own.
    core::Stopwatch clock;
    r.render(data, {width, height, 0});
    std::size_t checksum = target->context->readImage().pixels.size();
    const double firstMs = 1000.0 * clock.seconds();

    std::vector<double> frameMs;
    for (long long k = 0; k < *frames; ++k) {
        if (cancel.cancelled()) return kExitCancelled;
        clock.restart();
        r.render(data, {width, height, 0});
        const render::Image image = target->context->readImage();
        frameMs.push_back(1000.0 * clock.seconds());
        checksum += image.pixels[(image.pixels.size() / 2) & ~std::size_t{3}];
    }
    const render::RenderStats stats = r.lastStats();

    // Picks at a few points across the image (the id pass and depth readback).
    std::vector<double> pickMs;
    int hits = 0;
    const int picks = int(std::clamp<long long>(*frames, 5, 50));
    for (int k = 0; k < picks; ++k) {
        const int x = width / 4 + (k % 5) * width / 10;
        const int y = height / 4 + (k / 5 % 5) * height / 10;
        clock.restart();
        const auto hit = r.pick(data, width, height, x, y);
        pickMs.push_back(1000.0 * clock.seconds());
        if (hit) ++hits;
    }
    std::ranges::sort(frameMs);
    std::ranges::sort(pickMs);
    const double med = median(frameMs), p90 = percentile(frameMs, 0.9);
    const double minMs = frameMs.front(), maxMs = frameMs.back();
    const double pickMed = median(pickMs);
    const std::string gl = target->context->description();

    if (json) {
        const core::Json out{{"bench", "render"},
                             {"world", doc->name.empty() ? path : doc->name},
                             {"width", width},
                             {"height", height},
                             {"frames", *frames},
                             {"samples", *samples},
                             {"first_frame_ms", firstMs},
                             {"frame_median_ms", med},
                             {"frame_p90_ms", p90},
                             {"frame_min_ms", minMs},
                             {"frame_max_ms", maxMs},
                             {"pick_median_ms", pickMed},
                             {"picks", picks},
                             {"pick_hits", hits},
                             {"draw_calls", stats.drawCalls},
                             {"triangles", stats.triangles},
                             {"gl", gl}};
        std::printf("%s\n", core::dumpJson(out).c_str());
    } else {
        std::printf("render benchmark on %s, %dx%d, %lld samples, %lld frames with the robot\n",
                    doc->name.empty() ? path.c_str() : doc->name.c_str(), width, height, *samples,
                    *frames);
        std::printf("  GL: %s\n", gl.c_str());
        std::printf("  %-40s %10.2f ms\n", "first frame (mesh upload)", firstMs);
        std::printf("  %-40s %10.2f ms\n", "frame incl. glFinish + readback, median", med);
        std::printf("  %-40s %10.2f ms\n", "frame, p90", p90);
        std::printf("  %-40s %10.2f ms\n", "frame, min", minMs);
        std::printf("  %-40s %10.2f ms\n", "frame, max", maxMs);
        std::printf("  %-40s %10.2f ms   (%d picks, %d hits)\n", "pick, median", pickMed, picks,
                    hits);
        std::printf("  %d draw calls, %zu triangles per frame\n", stats.drawCalls, stats.triangles);
    }
    if (checksum == 1) std::printf(" ");
    return kExitOk;
}

} // namespace

CommandSpec benchRenderCommand() {
    CommandSpec spec;
    spec.name = "render";
    spec.summary = "off-screen frame time";
    spec.usage =
        "tamp bench render [--world FILE] [--size WxH] [--frames N] [--samples N] [--json]";
    spec.description =
        "Renders a world (default worlds/library.xml) with the TIAGo off-screen (OSMesa) and "
        "times each frame including glFinish and the readback of the image: median, p90, min "
        "and max, plus the first frame (mesh upload) and the median time of a pick.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"world", "FILE", "world file (default worlds/library.xml)"},
                    {"size", "WxH", "image size in pixels (default 1280x720)"},
                    {"frames", "N", "timed frames (default 30)"},
                    {"samples", "N", "multisampling, 1..16 (default 4)"},
                    {"json", "", "print one JSON object with the figures"}};
    spec.run = run;
    return spec;
}

} // namespace ts::cli
