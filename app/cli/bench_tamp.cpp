// SPDX-License-Identifier: Apache-2.0
// `tamp bench tamp`: the thesis's experiments (section 7) over many seeds, whole or as one
// shard of the (world, seed) grid written as JSON lines; `tamp bench merge`: the table of
// such shards put together (issue 17, "Many runs at once").
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli.h"
#include "robot_args.h"

#include "core/json.h"
#include "core/paths.h"
#include "core/text_file.h"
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

/// One (world, seed) run: a JSON line of `--jsonl`, read back by `bench merge`.
struct RunFigures {
    long long index = 0; ///< position in the (world, seed) grid, world-major, from 0
    long long seeds = 0; ///< seeds per world of the grid
    std::string world;   ///< as given to --world
    long long seed = 0;
    bool success = false;
    std::string outcome; ///< the SolveStatus ("solved", "gave-up", ...)
    std::string message;
    double compute = 0.0; ///< s: the loop's wall time
    double solver = 0.0;  ///< s: task planning
    int iterations = 0;
    int planLength = 0; ///< executed plan steps
    tamp::ExecutionMetrics metrics;
};

core::Json toJson(const RunFigures& r) {
    return core::Json{{"benchmark", "tamp"},
                      {"index", r.index},
                      {"seeds", r.seeds},
                      {"world", r.world},
                      {"seed", r.seed},
                      {"success", r.success},
                      {"outcome", r.outcome},
                      {"message", r.message},
                      {"compute", r.compute},
                      {"solver", r.solver},
                      {"iterations", r.iterations},
                      {"planLength", r.planLength},
                      {"metrics", r.metrics.toJson()}};
}

/// A run read back; the sentence says what is wrong with the line.
std::optional<std::string> fromJson(const core::Json& j, RunFigures& r) {
    if (!j.is_object()) return "not a JSON object";
    if (auto b = j.find("benchmark"); b == j.end() || *b != "tamp")
        return "not a `tamp bench tamp` run (no \"benchmark\": \"tamp\")";
    auto need = [&](const char* key, auto ok) -> const core::Json* {
        auto it = j.find(key);
        return it != j.end() && ok(*it) ? &*it : nullptr;
    };
    auto isInt = [](const core::Json& v) { return v.is_number_integer(); };
    auto isNum = [](const core::Json& v) { return v.is_number(); };
    auto isStr = [](const core::Json& v) { return v.is_string(); };
    auto isBool = [](const core::Json& v) { return v.is_boolean(); };
    auto isObj = [](const core::Json& v) { return v.is_object(); };
    struct Field {
        const char* key;
        const char* what;
        bool present;
    };
    const Field fields[] = {{"world", "a string", need("world", isStr) != nullptr},
                            {"seed", "an integer", need("seed", isInt) != nullptr},
                            {"success", "true or false", need("success", isBool) != nullptr},
                            {"outcome", "a string", need("outcome", isStr) != nullptr},
                            {"compute", "a number", need("compute", isNum) != nullptr},
                            {"solver", "a number", need("solver", isNum) != nullptr},
                            {"iterations", "an integer", need("iterations", isInt) != nullptr},
                            {"planLength", "an integer", need("planLength", isInt) != nullptr},
                            {"metrics", "an object", need("metrics", isObj) != nullptr}};
    for (const Field& f : fields)
        if (!f.present) return std::string("\"") + f.key + "\" is missing or not " + f.what;
    for (const char* key : {"index", "seeds"})
        if (j.contains(key) && !j[key].is_number_integer())
            return std::string("\"") + key + "\" is not an integer";
    r.index = j.value("index", 0LL);
    r.seeds = j.value("seeds", 0LL);
    r.world = j["world"].get<std::string>();
    r.seed = j["seed"].get<long long>();
    r.success = j["success"].get<bool>();
    r.outcome = j["outcome"].get<std::string>();
    r.message = j.contains("message") && j["message"].is_string() ? j["message"].get<std::string>()
                                                                  : std::string();
    r.compute = j["compute"].get<double>();
    r.solver = j["solver"].get<double>();
    r.iterations = j["iterations"].get<int>();
    r.planLength = j["planLength"].get<int>();
    r.metrics = tamp::ExecutionMetrics::fromJson(j["metrics"]);
    return std::nullopt;
}

struct WorldFigures {
    std::string world;
    int runs = 0;
    int solved = 0;
    std::vector<double> compute; // planning compute per run (s): the loop's wall time
    std::vector<double> solver, iterations;
    // Of the solved runs only: a run that failed moved for part of the task.
    std::vector<double> execution, travel, ratio;
    std::vector<std::string> failures;
};

/// The runs by world, in the order the worlds first appear.
std::vector<WorldFigures> aggregate(const std::vector<RunFigures>& runs) {
    std::vector<WorldFigures> all;
    for (const RunFigures& r : runs) {
        auto f = std::ranges::find(all, r.world, &WorldFigures::world);
        if (f == all.end()) {
            all.push_back({});
            all.back().world = r.world;
            f = all.end() - 1;
        }
        ++f->runs;
        if (r.success) {
            ++f->solved;
            f->execution.push_back(r.metrics.duration);
            f->travel.push_back(r.metrics.baseTravel);
            f->ratio.push_back(r.metrics.ratio());
        } else {
            f->failures.push_back("seed " + std::to_string(r.seed) + ": " + r.message);
        }
        f->compute.push_back(r.compute);
        f->solver.push_back(r.solver);
        f->iterations.push_back(double(r.iterations));
    }
    return all;
}

void printFigures(const std::vector<WorldFigures>& all, long long seeds, bool json) {
    if (json) {
        core::Json out{{"benchmark", "tamp"}, {"seeds", seeds}};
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
                          {"executionMedian", percentile(f.execution, 0.5)},
                          {"executionP90", percentile(f.execution, 0.9)},
                          {"baseTravelMedian", percentile(f.travel, 0.5)},
                          {"baseTravelP90", percentile(f.travel, 0.9)},
                          {"durationOverBoundMedian", percentile(f.ratio, 0.5)},
                          {"failures", f.failures}});
        std::printf("%s\n", core::dumpJson(out, 2).c_str());
        return;
    }
    std::printf("%-16s %6s %8s %10s %10s %10s %10s %8s %10s %10s %8s\n", "world", "runs", "success",
                "median s", "p10 s", "p90 s", "solver s", "iters", "exec s", "travel m", "/bound");
    for (const auto& f : all) {
        std::printf("%-16s %6d %7.0f%% %10.2f %10.2f %10.2f %10.2f %8.1f %10.1f %10.2f %8.2f\n",
                    f.world.c_str(), f.runs, f.runs ? 100.0 * f.solved / f.runs : 0.0,
                    percentile(f.compute, 0.5), percentile(f.compute, 0.1),
                    percentile(f.compute, 0.9), percentile(f.solver, 0.5),
                    percentile(f.iterations, 0.5), percentile(f.execution, 0.5),
                    percentile(f.travel, 0.5), percentile(f.ratio, 0.5));
        for (const auto& s : f.failures)
            std::printf("    %s\n", s.c_str());
    }
}

/// "K/N" with whole numbers 1 <= K <= N.
std::optional<std::pair<long long, long long>> parseShard(const std::string& text) {
    const auto slash = text.find('/');
    if (slash == std::string::npos) return std::nullopt;
    auto whole = [](std::string_view s) -> std::optional<long long> {
        long long n = 0;
        auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), n);
        if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
        return n;
    };
    const std::string_view all(text);
    auto k = whole(all.substr(0, slash));
    auto n = whole(all.substr(slash + 1));
    if (!k || !n || *k < 1 || *k > *n) return std::nullopt;
    return std::pair{*k, *n};
}

int runBench(const ParsedArgs& args) {
    auto seeds = args.integer("seeds", 20);
    auto timeout = args.seconds("timeout", 120.0);
    if (!seeds || !timeout || *seeds < 1) return kExitBadInput;
    long long shard = 1;
    long long shards = 1;
    if (auto text = args.value("shard")) {
        auto kn = parseShard(*text);
        if (!kn) {
            std::fprintf(stderr,
                         "tamp bench tamp: --shard expects K/N with whole numbers 1 <= K <= N "
                         "(shard K of N), got '%s'\n",
                         text->c_str());
            return kExitBadInput;
        }
        std::tie(shard, shards) = *kn;
    }
    std::vector<std::string> worlds = args.values("world");
    if (worlds.empty()) worlds = {"library", "hampered", "close_quarters"};
    const bool json = args.has("json");
    const auto jsonl = args.value("jsonl");
    const bool linesToStdout = jsonl && *jsonl == "-";
    if (linesToStdout && json) {
        std::fprintf(stderr, "tamp bench tamp: --json and --jsonl - would both write to "
                             "standard output\n");
        return kExitBadInput;
    }
    // The worlds are read before any run, so a wrong name fails at once.
    std::vector<std::pair<std::string, world::WorldDocument>> docs;
    for (const auto& name : worlds) {
        std::string path = name.find('/') != std::string::npos || name.ends_with(".xml")
                               ? name
                               : core::findDataFile("worlds/" + name + ".xml");
        if (path.empty())
            return reportError("bench tamp",
                               core::notFound("bundled world '" + name + "' not found"));
        auto doc = world::loadWorld(path);
        if (!doc) return reportError("bench tamp", doc.error());
        docs.emplace_back(path, std::move(*doc));
    }
    // The JSON lines' file is opened before any run, so an unwritable path fails at once.
    struct Closer {
        void operator()(std::FILE* f) const { std::fclose(f); }
    };
    std::unique_ptr<std::FILE, Closer> ownLines;
    std::FILE* lines = linesToStdout ? stdout : nullptr;
    if (jsonl && !linesToStdout) {
        ownLines.reset(std::fopen(jsonl->c_str(), "w"));
        if (!ownLines)
            return reportError("bench tamp", core::ioError("cannot write " + *jsonl + ": " +
                                                           std::strerror(errno)));
        lines = ownLines.get();
    }

    // Each world's robot (its <robot urdf>, or --robot over all), loaded before any run.
    std::vector<robot::RobotModelPtr> models;
    for (const auto& d : docs) {
        auto model = robotFor(args, &d.second);
        if (!model) return reportError("bench tamp", model.error());
        models.push_back(*model);
    }
    auto domain = tamp::loadTiagoDomain();
    if (!domain) return reportError("bench tamp", domain.error());
    std::vector<RunFigures> runs;
    for (std::size_t w = 0; w < docs.size(); ++w) {
        const auto& [path, doc] = docs[w];
        world::PlannerSettings settings = doc.planner;
        settings.timeBudget = *timeout;
        for (long long s = 1; s <= *seeds; ++s) {
            const long long index = static_cast<long long>(w) * *seeds + (s - 1);
            if (index % shards != shard - 1) continue;
            if (interruptToken().cancelled()) return kExitCancelled;
            auto backend = tamp::GeometricBackend::create(doc, models[w], std::uint64_t(s));
            if (!backend) return reportError("bench tamp", backend.error());
            auto planner = tamp::makePddlPlanner();
            auto options = tamp::solveOptions(doc, doc.goals, settings, std::uint64_t(s));
            if (!options) return reportError("bench tamp", options.error());
            tamp::SolveOptions& o = *options;
            o.cancel = interruptToken();
            o.worldName = path;
            auto r = tamp::solve(**backend, *planner, *domain, o);
            RunFigures f;
            f.index = index;
            f.seeds = *seeds;
            f.world = worlds[w];
            f.seed = s;
            f.success = r.status == tamp::SolveStatus::Solved;
            f.outcome = tamp::toString(r.status);
            f.message = r.message;
            f.compute = r.record.totals.wall;
            f.solver = r.record.totals.solver;
            f.iterations = r.record.totals.iterations;
            f.planLength = static_cast<int>(r.record.executedPlan.size());
            if (r.record.metrics) f.metrics = *r.record.metrics;
            if (lines) {
                // One whole line per run, flushed: a shard stopped half-way keeps its runs.
                std::fputs((core::dumpJson(toJson(f)) + "\n").c_str(), lines);
                std::fflush(lines);
            }
            if (!json)
                std::fprintf(stderr, "%s seed %lld: %s in %.2f s\n", worlds[w].c_str(), s,
                             f.outcome.c_str(), f.compute);
            runs.push_back(std::move(f));
        }
    }
    if (ownLines && (std::ferror(lines) || std::fclose(ownLines.release()) != 0))
        return reportError("bench tamp",
                           core::ioError("cannot write every run to " + *jsonl +
                                         (errno ? std::string(": ") + std::strerror(errno) : "")));
    if (!linesToStdout) printFigures(aggregate(runs), *seeds, json);
    return kExitOk;
}

int runMerge(const ParsedArgs& args) {
    std::vector<RunFigures> runs;
    std::map<std::pair<std::string, long long>, std::string> seen; // run -> "file:line"
    std::vector<core::Error> errors;
    long long seeds = 0;
    for (const std::string& file : args.positional) {
        auto text = core::readTextFile(file);
        if (!text) return reportError("bench merge", text.error());
        int lineNo = 0;
        for (std::size_t at = 0; at < text->size();) {
            std::size_t end = text->find('\n', at);
            if (end == std::string::npos) end = text->size();
            const std::string line = text->substr(at, end - at);
            at = end + 1;
            ++lineNo;
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
            const core::SourceLocation where{file, lineNo, 0};
            auto j = core::parseJson(line, file);
            if (!j) {
                core::SourceLocation pos = where;
                if (j.error().location) pos.column = j.error().location->column;
                errors.push_back(core::badInput("not a JSON line: " + j.error().message, pos));
                continue;
            }
            RunFigures r;
            if (auto why = fromJson(*j, r)) {
                errors.push_back(core::badInput(*why, where));
                continue;
            }
            const std::string here = file + ":" + std::to_string(lineNo);
            auto [it, fresh] = seen.emplace(std::pair{r.world, r.seed}, here);
            if (!fresh) {
                errors.push_back(core::badInput("a second run of world '" + r.world + "' seed " +
                                                    std::to_string(r.seed) + " (the first is at " +
                                                    it->second + ")",
                                                where));
                continue;
            }
            seeds = std::max(seeds, r.seeds);
            runs.push_back(std::move(r));
        }
    }
    if (!errors.empty()) {
        for (const auto& e : errors)
            std::fprintf(stderr, "tamp bench merge: %s\n", e.format().c_str());
        return kExitBadInput;
    }
    // The grid's order (world-major, then seed), as one unsharded run prints it.
    std::ranges::stable_sort(runs, {}, [](const RunFigures& r) {
        return std::pair{r.index, r.seed};
    });
    const auto all = aggregate(runs);
    for (const auto& f : all)
        if (f.runs < seeds)
            std::fprintf(stderr,
                         "tamp bench merge: world '%s' has %d of %lld runs (is a shard "
                         "missing?)\n",
                         f.world.c_str(), f.runs, seeds);
    if (seeds == 0)
        for (const auto& f : all)
            seeds = std::max<long long>(seeds, f.runs);
    printFigures(all, seeds, args.has("json"));
    return kExitOk;
}

} // namespace

CommandSpec benchTampCommand() {
    CommandSpec spec;
    spec.name = "tamp";
    spec.summary = "the thesis experiments over many seeds";
    spec.usage = "tamp bench tamp [--world NAME]... [--seeds N] [--timeout S] [--shard K/N] "
                 "[--jsonl FILE] [--json]";
    spec.description =
        "Solves library, hampered and close_quarters (or the given worlds) with seeds 1..N and "
        "prints the success rate and percentiles of the planning compute time (the loop's "
        "wall time; no animation), and the medians of the solved runs' execution duration, "
        "base travel and duration / lower bound (as in `tamp solve`). --shard K/N runs only "
        "the runs i (i = 0, 1, ... over worlds, then seeds) with i mod N = K - 1; --jsonl "
        "writes one JSON object per run (- for standard output), which `tamp bench merge` "
        "puts together.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"},
                    {"world", "NAME", "bundled world name or path", true},
                    {"seeds", "N", "seeds per world (default 20)"},
                    {"timeout", "S", "time budget per run (default 120)"},
                    {"shard", "K/N", "run only shard K of N of the (world, seed) grid"},
                    {"jsonl", "FILE", "write one JSON line per run to FILE (- for stdout)"}};
    for (auto& o : robotOptions())
        spec.options.push_back(std::move(o));
    spec.run = runBench;
    return spec;
}

CommandSpec benchMergeCommand() {
    CommandSpec spec;
    spec.name = "merge";
    spec.summary = "the table of `bench tamp --jsonl` shards put together";
    spec.usage = "tamp bench merge FILE... [--json]";
    spec.description =
        "Reads the JSON lines that `tamp bench tamp --shard K/N --jsonl FILE` wrote and "
        "prints the table (or with --json the object) one unsharded `tamp bench tamp` run "
        "prints. A line that is not a run, or a second run of the same world and seed, is "
        "refused with its file:line (exit 1); a world with fewer runs than seeds is reported.";
    spec.minPositional = 1;
    spec.maxPositional = -1;
    spec.options = {{"json", "", "print one JSON object with the figures"}};
    spec.run = runMerge;
    return spec;
}

} // namespace ts::cli
