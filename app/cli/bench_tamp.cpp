// SPDX-License-Identifier: Apache-2.0
// `tamp bench tamp`: the thesis's experiments (section 7) over many seeds.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"

#include "core/json.h"
#include "core/paths.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/solve_request.h"
#include "world/world_file.h"

namespace ts::cli {

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    double idx = p * double(v.size() - 1);
    auto lo = static_cast<std::size_t>(idx);
    std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (idx - double(lo)) * (v[hi] - v[lo]);
}

struct WorldFigures {
    std::string world;
    int runs = 0;
    int solved = 0;
    std::vector<double> compute; // planning compute per run (s): the loop's wall time
    std::vector<double> solver, iterations;
    std::vector<std::string> failures;
};

int runBench(const ParsedArgs& args) {
    auto seeds = args.integer("seeds", 20);
    auto timeout = args.seconds("timeout", 120.0);
    if (!seeds || !timeout || *seeds < 1) return kExitBadInput;
    std::vector<std::string> worlds = args.values("world");
    if (worlds.empty()) worlds = {"library", "hampered", "close_quarters"};
    const bool json = args.has("json");
    auto model = robot::tiago::loadTiago();
    if (!model) return reportError("bench tamp", model.error());
    auto domain = tamp::loadTiagoDomain();
    if (!domain) return reportError("bench tamp", domain.error());
    std::vector<WorldFigures> all;
    for (const auto& name : worlds) {
        std::string path = name.find('/') != std::string::npos || name.ends_with(".xml")
                               ? name
                               : core::findDataFile("worlds/" + name + ".xml");
        if (path.empty())
            return reportError("bench tamp",
                               core::notFound("bundled world '" + name + "' not found"));
        auto doc = world::loadWorld(path);
        if (!doc) return reportError("bench tamp", doc.error());
        world::PlannerSettings settings = doc->planner;
        settings.timeBudget = *timeout;
        WorldFigures f;
        f.world = name;
        for (long long s = 1; s <= *seeds; ++s) {
            if (interruptToken().cancelled()) return kExitCancelled;
            auto backend = tamp::GeometricBackend::create(*doc, *model, std::uint64_t(s));
            if (!backend) return reportError("bench tamp", backend.error());
            auto planner = tamp::makePddlPlanner();
            auto options = tamp::solveOptions(*doc, doc->goals, settings, std::uint64_t(s));
            if (!options) return reportError("bench tamp", options.error());
            tamp::SolveOptions& o = *options;
            o.cancel = interruptToken();
            o.worldName = path;
            auto r = tamp::solve(**backend, *planner, *domain, o);
            ++f.runs;
            if (r.status == tamp::SolveStatus::Solved)
                ++f.solved;
            else
                f.failures.push_back("seed " + std::to_string(s) + ": " + r.message);
            f.compute.push_back(r.record.totals.wall);
            f.solver.push_back(r.record.totals.solver);
            f.iterations.push_back(double(r.record.totals.iterations));
            if (!json)
                std::fprintf(stderr, "%s seed %lld: %s in %.2f s\n", name.c_str(), s,
                             tamp::toString(r.status), r.record.totals.wall);
        }
        all.push_back(std::move(f));
    }
    if (json) {
        core::Json out{{"benchmark", "tamp"}, {"seeds", *seeds}};
        core::Json& ws = out["worlds"] = core::Json::array();
        for (const auto& f : all)
            ws.push_back({{"world", f.world},
                          {"runs", f.runs},
                          {"solved", f.solved},
                          {"successRate", f.runs ? double(f.solved) / f.runs : 0.0},
                          {"computeMedian", percentile(f.compute, 0.5)},
                          {"computeP10", percentile(f.compute, 0.1)},
                          {"computeP90", percentile(f.compute, 0.9)},
                          {"computeMax", percentile(f.compute, 1.0)},
                          {"solverMedian", percentile(f.solver, 0.5)},
                          {"iterationsMedian", percentile(f.iterations, 0.5)},
                          {"failures", f.failures}});
        std::printf("%s\n", core::dumpJson(out, 2).c_str());
        return kExitOk;
    }
    std::printf("%-16s %6s %8s %10s %10s %10s %10s %8s\n", "world", "runs", "success", "median s",
                "p10 s", "p90 s", "solver s", "iters");
    for (const auto& f : all) {
        std::printf("%-16s %6d %7.0f%% %10.2f %10.2f %10.2f %10.2f %8.1f\n", f.world.c_str(),
                    f.runs, f.runs ? 100.0 * f.solved / f.runs : 0.0, percentile(f.compute, 0.5),
                    percentile(f.compute, 0.1), percentile(f.compute, 0.9),
                    percentile(f.solver, 0.5), percentile(f.iterations, 0.5));
        for (const auto& s : f.failures)
            std::printf("    %s\n", s.c_str());
    }
    return kExitOk;
}

} // namespace

CommandSpec benchTampCommand() {
    CommandSpec spec;
    spec.name = "tamp";
    spec.summary = "the thesis experiments over many seeds";
    spec.usage = "tamp bench tamp [--world NAME]... [--seeds N] [--timeout S] [--json]";
    spec.description = "Solves library, hampered and close_quarters (or the given worlds) with "
                       "seeds 1..N and prints the success rate and percentiles of the planning "
                       "compute time (the loop's wall time; no animation).";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"},
                    {"world", "NAME", "bundled world name or path", true},
                    {"seeds", "N", "seeds per world (default 20)"},
                    {"timeout", "S", "time budget per run (default 120)"}};
    spec.run = runBench;
    return spec;
}

} // namespace ts::cli
