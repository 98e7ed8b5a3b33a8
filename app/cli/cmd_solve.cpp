// SPDX-License-Identifier: Apache-2.0
// `tamp solve` and `tamp export-pddl`: the task-and-motion loop on a world file.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli.h"
#include "robot_args.h"

#include "core/parse.h"
#include "core/text_file.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/solve_request.h"
#include "world/world_file.h"

namespace ts::cli {

namespace {

struct Prepared {
    world::WorldDocument doc;
    std::unique_ptr<tamp::GeometricBackend> backend;
    std::unique_ptr<tamp::TaskPlanner> planner;
    std::string domain;
    tamp::SolveOptions options;
};

/// Loads the world, the robot and the planner; applies the command-line settings.
core::Result<Prepared> prepare(const ParsedArgs& args) {
    Prepared p;
    auto doc = world::loadWorld(args.positional.front());
    if (!doc) return std::unexpected(doc.error());
    p.doc = std::move(*doc);
    auto model = robotFor(args, &p.doc);
    if (!model) return std::unexpected(model.error());
    auto seed = args.integer("seed", static_cast<long long>(p.doc.planner.seed));
    if (!seed) return core::fail(core::badInput("--seed expects an integer"));
    if (*seed < 0) return core::fail(core::badInput("--seed must not be negative"));
    world::PlannerSettings settings = p.doc.planner;
    if (auto text = args.value("timeout")) {
        auto t = core::parseSeconds(*text, "--timeout");
        if (!t) return core::fail(t.error());
        settings.timeBudget = *t;
    }
    settings.optimal = settings.optimal || args.has("optimal");
    for (auto [option, field] : {std::pair{"max-iterations", &settings.maxIterations},
                                 std::pair{"max-base-poses", &settings.maxBasePoses},
                                 std::pair{"max-no-plan-rounds", &settings.maxNoPlanRounds}}) {
        if (!args.value(option)) continue;
        auto v = args.integer(option, *field);
        if (!v || *v < 1 || *v > 1'000'000)
            return core::fail(core::badInput(std::string("--") + option +
                                             " expects a whole number from 1 to 1000000"));
        *field = static_cast<int>(*v);
    }
    // --goal replaces the world's goals; the same parser as the world file's <goal>.
    std::vector<world::Goal> goals;
    for (const auto& text : args.values("goal")) {
        auto g = world::parseGoal(text, p.doc.scene);
        if (!g) return core::fail(core::badInput("--goal: " + g.error().message));
        // A --goal that is one of the world's goals keeps its pinned placement.
        const auto same = std::ranges::find_if(p.doc.goals, [&](const world::Goal& w) {
            return w.predicate == g->predicate && w.args == g->args;
        });
        if (same != p.doc.goals.end()) g->pin = same->pin;
        goals.push_back(std::move(*g));
    }
    if (goals.empty()) goals = p.doc.goals;
    if (goals.empty())
        return core::fail(core::badInput("the world has no <goal> and no --goal was given"));
    auto options = tamp::solveOptions(p.doc, goals, settings, static_cast<std::uint64_t>(*seed));
    if (!options) return std::unexpected(options.error());
    p.options = std::move(*options);
    p.options.cancel = interruptToken();
    p.options.worldName = args.positional.front();
    auto backend = tamp::GeometricBackend::create(p.doc, *model, p.options.seed);
    if (!backend) return std::unexpected(backend.error());
    p.backend = std::move(*backend);
    p.planner = tamp::makePddlPlanner();
    auto domain = tamp::loadTiagoDomain();
    if (!domain) return std::unexpected(domain.error());
    p.domain = std::move(*domain);
    return p;
}

int exitFor(const tamp::SolveResult& r) {
    switch (r.status) {
    case tamp::SolveStatus::Solved:
    case tamp::SolveStatus::Stopped: return kExitOk;
    case tamp::SolveStatus::Unsolvable: return kExitUnsolvable;
    case tamp::SolveStatus::Timeout:
    case tamp::SolveStatus::GaveUp: return kExitLimit;
    case tamp::SolveStatus::Cancelled: return kExitCancelled;
    case tamp::SolveStatus::Failed: return exitCodeFor(r.errorCode);
    }
    return kExitInternal;
}

core::Status writePddl(const std::string& dir, const std::string& domain,
                       const tamp::IterationRecord& it) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return core::fail(core::ioError("cannot create folder " + dir + ": " + ec.message()));
    if (auto s = core::writeFileAtomic(dir + "/domain.pddl", domain); !s) return s;
    if (auto s = core::writeFileAtomic(dir + "/problem.pddl", it.problemText); !s) return s;
    if (it.planStatus == tamp::PlanStatus::Solved)
        if (auto s = core::writeFileAtomic(dir + "/plan.pddl", tamp::planText(it.plan)); !s)
            return s;
    return {};
}

void printTables(const tamp::ExecutionRecord& rec) {
    std::printf("\n%-5s %-7s %9s %10s %10s %6s %8s  %s\n", "iter", "solver", "seconds", "evaluated",
                "generated", "plan", "learned", "outcome");
    for (const auto& it : rec.iterations) {
        std::string outcome = it.planStatus != tamp::PlanStatus::Solved
                                  ? tamp::toString(it.planStatus)
                              : it.failedAction.empty() ? "executed"
                                                        : "failed: " + it.failure;
        std::printf("%-5d %-7s %9.3f %10llu %10llu %6s %8zu  %s\n", it.index, it.solver.c_str(),
                    it.seconds, static_cast<unsigned long long>(it.evaluated),
                    static_cast<unsigned long long>(it.generated),
                    it.planStatus == tamp::PlanStatus::Solved
                        ? std::to_string(it.plan.size()).c_str()
                        : "-",
                    it.learned.size(), outcome.c_str());
    }
    const auto& t = rec.totals;
    std::printf("\n%-28s %10s\n", "process", "seconds");
    std::printf("%-28s %10.3f\n", "task planner", t.solver);
    std::printf("%-28s %10.3f\n", "IK", t.ik);
    std::printf("%-28s %10.3f\n", "arm planning", t.armPlanning);
    std::printf("%-28s %10.3f\n", "base planning", t.basePlanning);
    std::printf("%-28s %10.3f\n", "pose sampling", t.sampling);
    std::printf("%-28s %10.3f\n", "trajectory duration", t.trajectoryDuration);
    std::printf("%-28s %10.3f\n", "wall time (planning)", t.wall);
    if (rec.metrics) {
        const tamp::ExecutionMetrics& m = *rec.metrics;
        std::printf("\n%-28s %10s\n", "execution", "value");
        std::printf("%-28s %10.3f\n", "duration (s)", m.duration);
        std::printf("%-28s %10.3f\n", "base travel (m)", m.baseTravel);
        std::printf("%-28s %10.3f\n", "base rotation (rad)", m.baseRotation);
        std::printf("%-28s %10.3f\n", "arm path length (rad)", m.armPathLength);
        std::printf("%-28s %10d\n", "base moves", m.baseMoves);
        if (m.boundArmAll > m.boundBase + m.boundArm)
            std::printf("%-28s %10.3f  (arm and torso; base %.3f + arm %.3f)\n", "lower bound (s)",
                        m.bound, m.boundBase, m.boundArm);
        else
            std::printf("%-28s %10.3f  (base %.3f + arm %.3f)\n", "lower bound (s)", m.bound,
                        m.boundBase, m.boundArm);
        if (m.bound > 0)
            std::printf("%-28s %10.2f\n", "duration / lower bound", m.ratio());
        else
            std::printf("%-28s %10s\n", "duration / lower bound", "-");
    }
    std::printf("\n%d iteration(s), %d action(s), %d learned fact(s)\n", t.iterations, t.actions,
                t.learnedFacts);
}

int runSolve(const ParsedArgs& args) {
    auto p = prepare(args);
    if (!p) return reportError("solve", p.error());
    const bool quiet = args.has("quiet");
    const bool tty = isatty(fileno(stderr)) != 0;
    tamp::EventSink sink;
    if (!quiet)
        sink = [tty](const tamp::Event& e) {
            std::string line = tamp::describe(e);
            if (tty) {
                if (line.size() > 150) line = line.substr(0, 147) + "...";
                std::fprintf(stderr, "\r\033[K%s", line.c_str());
                if (e.kind == tamp::EventKind::Finished) std::fputc('\n', stderr);
            } else if (e.kind != tamp::EventKind::ActionStarted) {
                std::fprintf(stderr, "%s\n", line.c_str());
            }
            std::fflush(stderr);
        };
    tamp::SolveResult r = tamp::solve(*p->backend, *p->planner, p->domain, p->options, sink);
    if (auto dir = args.value("export-pddl")) {
        for (const auto& it : r.record.iterations)
            if (auto s = writePddl(*dir + "/iteration-" + std::to_string(it.index), p->domain, it);
                !s)
                return reportError("solve", s.error());
    }
    if (auto file = args.value("record"))
        if (auto s = r.record.write(*file); !s) return reportError("solve", s.error());
    if (!quiet) printTables(r.record);
    if (r.status == tamp::SolveStatus::Solved) {
        std::printf("solved: %s\n", r.message.c_str());
    } else {
        std::printf("%s: %s\n", tamp::toString(r.status), r.message.c_str());
    }
    return exitFor(r);
}

int runExport(const ParsedArgs& args) {
    auto out = args.value("out");
    if (!out) return reportError("export-pddl", core::badInput("--out DIR is required"));
    auto k = args.integer("iteration", 1);
    if (!k) return kExitBadInput;
    if (*k < 1) return reportError("export-pddl", core::badInput("--iteration starts at 1"));
    auto p = prepare(args);
    if (!p) return reportError("export-pddl", p.error());
    p->options.stopAfterIteration = static_cast<int>(*k);
    tamp::SolveResult r = tamp::solve(*p->backend, *p->planner, p->domain, p->options);
    if (static_cast<long long>(r.record.iterations.size()) < *k) {
        core::Error e(r.status == tamp::SolveStatus::Failed ? r.errorCode
                                                            : core::ErrorCode::BadInput,
                      "the loop ended (" + std::string(tamp::toString(r.status)) + ": " +
                          r.message + ") after " + std::to_string(r.record.iterations.size()) +
                          " iteration(s), before iteration " + std::to_string(*k));
        return reportError("export-pddl", e);
    }
    const auto& it = r.record.iterations[static_cast<std::size_t>(*k - 1)];
    if (auto s = writePddl(*out, p->domain, it); !s) return reportError("export-pddl", s.error());
    std::printf("wrote %s/domain.pddl and %s/problem.pddl%s (iteration %lld)\n", out->c_str(),
                out->c_str(), it.planStatus == tamp::PlanStatus::Solved ? " and plan.pddl" : "",
                *k);
    return kExitOk;
}

} // namespace

CommandSpec solveCommand() {
    CommandSpec spec;
    spec.name = "solve";
    spec.summary = "run the task-and-motion loop on a world";
    spec.usage = "tamp solve WORLD [--goal ATOM]... [options]";
    spec.description =
        "Plans with the PDDL planner, executes each action in geometry (IK, arm and base "
        "planning), learns facts from every refusal and replans until the goal holds. "
        "Goals default to the world file's <goal> elements; a goal's pinned placement (x, y, "
        "yaw on its <goal>) must be met within 1 cm and 5 degrees. Prints a progress line and, at "
        "the end, per-iteration and total tables. Exit status 2 when the goal is proved "
        "unreachable, 3 when a limit ran out first (time, iterations, base poses, rounds "
        "without a plan: nothing is proved, the message says which option raises it). The "
        "execution table gives how long and how far the robot moves and a lower bound for "
        "the same base poses and grasps at the TIAGo's speed limits.";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {
        {"goal", "ATOM", "goal atom, e.g. \"(attached_to cube1 table-2)\"", true},
        {"seed", "N", "random seed (default: the world's)"},
        {"optimal", "", "after FF, search for a cost-optimal plan with A*"},
        {"timeout", "S", "overall time budget in seconds (default: the world's)"},
        {"max-iterations", "N", "iterations of planning and inference (default: the world's)"},
        {"max-base-poses", "N", "base poses tried per item before giving up (default: 4-8)"},
        {"max-no-plan-rounds", "N", "rounds of new poses without a plan (default 6)"},
        {"export-pddl", "DIR", "write every iteration's domain, problem and plan under DIR"},
        {"record", "FILE", "write the execution record (JSON) to FILE"},
        {"quiet", "", "no progress line and no tables, only the final sentence"},
    };
    for (auto& o : robotOptions())
        spec.options.push_back(std::move(o));
    spec.run = runSolve;
    return spec;
}

CommandSpec exportPddlCommand() {
    CommandSpec spec;
    spec.name = "export-pddl";
    spec.summary = "write the PDDL domain and problem of a world";
    spec.usage = "tamp export-pddl WORLD --out DIR [options]";
    spec.description =
        "Writes domain.pddl and problem.pddl (and plan.pddl when the planner solved it) "
        "exactly as the task planner saw them in the given iteration of the loop (default 1); "
        "a pinned goal appears as a position object pinned_ITEM_pos with its obj_at goal.";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {
        {"out", "DIR", "output folder (created if needed)"},
        {"goal", "ATOM", "goal atom (default: the world's goals)", true},
        {"seed", "N", "random seed (default: the world's)"},
        {"iteration", "K", "which iteration's problem to write (default 1)"},
        {"optimal", "", "use the optimal planner setting"},
        {"timeout", "S", "time budget for the iterations before K"},
    };
    for (auto& o : robotOptions())
        spec.options.push_back(std::move(o));
    spec.run = runExport;
    return spec;
}

} // namespace ts::cli
