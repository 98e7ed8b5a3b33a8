// SPDX-License-Identifier: Apache-2.0
// `tamp bench pddl`: the task planners over a PDDL suite (issue 3 "Speed"): coverage, cost,
// expansions and time per problem, medians per domain side by side with REFERENCE.md's
// FF / LAMA / astar(lmcut) figures, plus h_FF evaluations per second on the thesis's library
// problem, blind A* expansions per second, and generated thesis problems (library with N
// cubes, the 25-cube hampered problem of section 7.2).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_startup.h"
#include "cli.h"
#include "core/cancel.h"
#include "core/json.h"
#include "core/text_file.h"
#include "pddl/grounder.h"
#include "pddl/heuristics.h"
#include "pddl/parser.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/search_space.h"
#include "pddl/validator.h"

namespace ts::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Per-thread CPU time: speed figures stay meaningful on a loaded machine.
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

struct ProblemSpec {
    std::string domain;      ///< folder name
    std::string problem;     ///< file name
    std::string domainPath;  ///< empty with domainText
    std::string problemPath; ///< empty with problemText
    std::string problemText; ///< generated problems
};

struct RunResult {
    std::string domain, problem, planner;
    std::string status; ///< solved / unsolvable / timeout / memory-limit / cancelled / error
    bool solved = false;
    bool valid = false;
    std::int64_t cost = 0;
    std::size_t length = 0;
    std::uint64_t expanded = 0, evaluated = 0;
    double seconds = 0, groundSeconds = 0, searchSeconds = 0;
    double cpuSeconds = 0; ///< parse + ground + search on this thread's CPU clock
    std::string engine, note;
    std::int64_t firstCost = -1; ///< planner anytime: the first plan's cost and length
    std::size_t firstLength = 0;
    std::size_t plans = 0; ///< planner anytime: plans found (the first and each cheaper one)
};

std::vector<ProblemSpec> discover(const std::string& suite, const std::vector<std::string>& only) {
    std::vector<ProblemSpec> out;
    std::error_code ec;
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(suite, ec))
        if (e.is_directory()) dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& dir : dirs) {
        std::string name = dir.filename().string();
        if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(dir, ec))
            if (e.is_regular_file() && e.path().extension() == ".pddl") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        bool shared = fs::exists(dir / "domain.pddl");
        std::vector<ProblemSpec> problems;
        for (const auto& f : files) {
            std::string file = f.filename().string();
            if (file.rfind("domain", 0) == 0) continue;
            ProblemSpec p;
            p.domain = name;
            p.problem = file;
            p.problemPath = f.string();
            p.domainPath =
                shared ? (dir / "domain.pddl").string() : (dir / ("domain_" + file)).string();
            if (!fs::exists(p.domainPath)) continue;
            problems.push_back(p);
        }
        // Natural order: "s9-4" before "s14-2", "problem12" before "problem18".
        auto key = [](const std::string& s) {
            std::string k;
            std::size_t i = 0;
            while (i < s.size()) {
                if (std::isdigit(static_cast<unsigned char>(s[i]))) {
                    std::size_t j = i;
                    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])))
                        ++j;
                    k += std::string(12 - std::min<std::size_t>(12, j - i), '0') +
                         s.substr(i, j - i);
                    i = j;
                } else {
                    k += s[i++];
                }
            }
            return k;
        };
        std::stable_sort(problems.begin(), problems.end(), [&](const auto& a, const auto& b) {
            return key(a.problem) < key(b.problem);
        });
        out.insert(out.end(), problems.begin(), problems.end());
    }
    return out;
}

// The thesis's library problem (experiment 7.1): n cubes on 12 shelves, k of them to be
// brought to the table. Same structure as tiago-thesis/library-n11-k11.pddl.
std::string libraryProblem(int n, int k) {
    const int shelves = 12;
    std::ostringstream s;
    s << "(define (problem library-n" << n << "-k" << k << ")\n  (:domain tiago-pick-place)\n";
    s << "  (:objects\n   ";
    for (int i = 1; i <= n; ++i)
        s << " cube" << i;
    for (int i = 1; i <= shelves; ++i)
        s << " shelf" << i;
    s << " table - item\n    arm1 - arm\n   ";
    for (int i = 1; i <= shelves; ++i)
        s << " base_shelf" << i;
    s << " base_table - base_pos\n   ";
    for (int i = 1; i <= n; ++i)
        s << " pos_cube" << i;
    for (int i = 1; i <= k; ++i)
        s << " place_table_" << i;
    s << " - arm_pos\n  )\n  (:init\n    (arm_at up_pos)\n    (free arm1)\n    (base_at "
         "base_table)\n";
    std::vector<std::string> bases;
    for (int i = 1; i <= shelves; ++i)
        bases.push_back("base_shelf" + std::to_string(i));
    bases.push_back("base_table");
    for (const auto& a : bases)
        for (const auto& b : bases)
            if (a != b) s << "    (base_path " << a << " " << b << ")\n";
    for (int i = 1; i <= shelves; ++i)
        s << "    (base_close_to shelf" << i << " base_shelf" << i << ")\n";
    s << "    (base_close_to table base_table)\n";
    for (int i = 1; i <= n; ++i) {
        int shelf = (i - 1) % shelves + 1;
        s << "    (graspable cube" << i << ")\n    (attached_to cube" << i << " shelf" << shelf
          << ")\n    (obj_at cube" << i << " pos_cube" << i << ")\n";
    }
    for (int i = 1; i <= k; ++i)
        s << "    (free_pos table place_table_" << i << ")\n";
    s << "  )\n  (:goal (and\n";
    for (int i = 1; i <= k; ++i)
        s << "    (attached_to cube" << i << " table)\n";
    s << "  ))\n)\n";
    return s.str();
}

// The thesis's hampered problem (section 7.2): 25 cubes in a 5 x 5 square on table1, the
// middle one to be moved to table2. Block facts as learned by the TAMP loop: a cube is
// blocked by the three cubes in front of it (the robot reaches in from row 0), so the
// middle cube needs 8 others moved out of the way first.
std::string hamperedProblem() {
    const int rows = 5, cols = 5, spare = 12;
    auto cube = [](int r, int c) { return "cube_" + std::to_string(r) + "_" + std::to_string(c); };
    std::ostringstream s;
    s << "(define (problem hampered-25)\n  (:domain tiago-pick-place)\n  (:objects\n   ";
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            s << " " << cube(r, c);
    s << " table1 table2 - item\n    arm1 - arm\n    base_table1 base_table2 - base_pos\n   ";
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
            s << " pos_" << cube(r, c);
    for (int i = 1; i <= spare; ++i)
        s << " spare1_" << i << " spare2_" << i;
    s << " - arm_pos\n  )\n  (:init\n    (arm_at up_pos)\n    (free arm1)\n    (base_at "
         "base_table1)\n";
    s << "    (base_path base_table1 base_table2)\n    (base_path base_table2 base_table1)\n";
    s << "    (base_close_to table1 base_table1)\n    (base_close_to table2 base_table2)\n";
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            s << "    (graspable " << cube(r, c) << ")\n    (attached_to " << cube(r, c)
              << " table1)\n    (obj_at " << cube(r, c) << " pos_" << cube(r, c) << ")\n";
            if (r == 0) continue;
            for (int dc = -1; dc <= 1; ++dc) {
                int c2 = c + dc;
                if (c2 < 0 || c2 >= cols) continue;
                s << "    (block " << cube(r - 1, c2) << " " << cube(r, c) << " pos_"
                  << cube(r - 1, c2) << " pos_" << cube(r, c) << ")\n";
            }
        }
    for (int i = 1; i <= spare; ++i)
        s << "    (free_pos table1 spare1_" << i << ")\n    (free_pos table2 spare2_" << i << ")\n";
    s << "  )\n  (:goal (attached_to " << cube(2, 2) << " table2))\n)\n";
    return s.str();
}

struct Loaded {
    pddl::Domain domain;
    pddl::Problem problem;
    pddl::GroundTask task;
};

core::Result<Loaded> load(const ProblemSpec& spec, double timeout) {
    auto domainText = core::readTextFile(spec.domainPath, 64u << 20);
    if (!domainText) return std::unexpected(domainText.error());
    auto domain = pddl::parseDomain(*domainText, spec.domainPath);
    if (!domain) return std::unexpected(domain.error());
    std::string problemText = spec.problemText;
    if (problemText.empty()) {
        auto t = core::readTextFile(spec.problemPath, 64u << 20);
        if (!t) return std::unexpected(t.error());
        problemText = *t;
    }
    auto problem = pddl::parseProblem(
        problemText, spec.problemPath.empty() ? spec.problem : spec.problemPath, *domain);
    if (!problem) return std::unexpected(problem.error());
    pddl::GroundOptions groundOptions;
    groundOptions.compileFreeParameters = true;
    auto task =
        pddl::ground(*domain, *problem, core::Deadline(timeout, interruptToken()), groundOptions);
    if (!task) return std::unexpected(task.error());
    return Loaded{std::move(*domain), std::move(*problem), std::move(*task)};
}

RunResult runOne(const ProblemSpec& spec, const std::string& planner, double timeout,
                 std::size_t memoryMB) {
    RunResult r;
    r.domain = spec.domain;
    r.problem = spec.problem;
    r.planner = planner;
    auto start = Clock::now();
    double cpuStart = cpuSeconds();
    auto loaded = load(spec, timeout);
    r.groundSeconds = since(start);
    if (!loaded) {
        r.seconds = r.groundSeconds;
        bool unsolvable = loaded.error().code == core::ErrorCode::Unsolvable;
        r.status = unsolvable
                       ? "unsolvable"
                       : (loaded.error().code == core::ErrorCode::Limit ? "timeout" : "error");
        r.note = loaded.error().message;
        return r;
    }
    pddl::SearchOptions o;
    if (planner == "astar") {
        o.planner = pddl::PlannerKind::AStar;
        o.heuristic = pddl::HeuristicKind::LmCut;
    } else if (planner == "astar-blind") {
        o.planner = pddl::PlannerKind::AStar;
        o.heuristic = pddl::HeuristicKind::Blind;
    } else if (planner == "auto") {
        o.planner = pddl::PlannerKind::Auto;
        o.optimal = true;
    } else if (planner == "lama") {
        o.planner = pddl::PlannerKind::Lama;
    } else if (planner == "anytime") {
        o.planner = pddl::PlannerKind::FF;
        o.anytime = true;
    } else if (planner == "ff-gbfs") {
        o.planner = pddl::PlannerKind::FF;
        o.lamaFallback = false;
    } else {
        o.planner = pddl::PlannerKind::FF;
    }
    o.timeoutSeconds = std::max(0.001, timeout - r.groundSeconds);
    o.memoryLimitMB = memoryMB;
    o.cancel = interruptToken();
    pddl::SearchResult s = pddl::search(loaded->task, o);
    r.seconds = since(start);
    r.cpuSeconds = cpuSeconds() - cpuStart;
    r.searchSeconds = s.stats.seconds;
    r.status = pddl::toString(s.status);
    r.expanded = s.stats.expanded;
    r.evaluated = s.stats.evaluated;
    r.engine = s.stats.engine;
    if (!s.improvements.empty()) {
        r.firstCost = s.improvements.front().cost;
        r.firstLength = s.improvements.front().length;
        r.plans = s.improvements.size();
    }
    if (s.status == pddl::SearchStatus::Solved) {
        r.cost = s.cost;
        r.length = s.plan.size();
        // Every plan is checked by the lifted validator (independent of the grounder).
        std::vector<pddl::PlanStep> steps;
        bool parsed = true;
        for (const std::string& name : s.steps) {
            auto step = pddl::parseStep(name);
            if (!step) {
                parsed = false;
                break;
            }
            steps.push_back(*step);
        }
        pddl::ValidationReport report;
        if (parsed) report = pddl::validatePlan(loaded->domain, loaded->problem, steps);
        r.valid = parsed && report.valid;
        r.solved = r.valid;
        if (!r.valid) {
            r.status = "invalid-plan";
            r.note = parsed ? report.summary() : "unparsable action name";
        } else if (!loaded->task.unitCost) {
            r.cost = report.cost;
        }
    }
    return r;
}

// REFERENCE.md per-problem table: seconds (or -1) for ff, lama-first, astar-lmcut.
struct Reference {
    double ff = -1, lama = -1, astar = -1;
};

std::map<std::pair<std::string, std::string>, Reference> readReference(const std::string& path) {
    std::map<std::pair<std::string, std::string>, Reference> out;
    auto text = core::readTextFile(path, 1u << 20);
    if (!text) return out;
    std::istringstream in(*text);
    std::string line;
    auto cell = [](const std::string& c) {
        std::string t = c;
        while (!t.empty() && t.front() == ' ')
            t.erase(t.begin());
        if (t.empty() || !(std::isdigit(static_cast<unsigned char>(t[0])))) return -1.0;
        return std::atof(t.c_str());
    };
    while (std::getline(in, line)) {
        if (line.size() < 2 || line[0] != '|') continue;
        std::vector<std::string> cells;
        std::string cur;
        for (std::size_t i = 1; i < line.size(); ++i) {
            if (line[i] == '|') {
                cells.push_back(cur);
                cur.clear();
            } else {
                cur += line[i];
            }
        }
        if (cells.size() != 5) continue;
        auto trim = [](std::string t) {
            while (!t.empty() && t.front() == ' ')
                t.erase(t.begin());
            while (!t.empty() && t.back() == ' ')
                t.pop_back();
            return t;
        };
        std::string problem = trim(cells[1]);
        if (problem.find(".pddl") == std::string::npos) continue;
        out[{trim(cells[0]), problem}] = {cell(cells[2]), cell(cells[3]), cell(cells[4])};
    }
    return out;
}

double median(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double x, const char* f = "%.2f") {
    if (x < 0) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

// h_FF evaluations per second on the states along a plan of the task (each state
// evaluated in turn, repeatedly, for about `seconds`).
double ffEvalsPerSecond(const pddl::GroundTask& task, const std::vector<pddl::ActionId>& plan,
                        double seconds) {
    pddl::SearchSpace space(task);
    std::vector<std::vector<std::uint64_t>> states{space.initialState()};
    for (pddl::ActionId a : plan) {
        std::vector<std::uint64_t> next(space.words());
        space.apply(states.back().data(), a, next.data());
        states.push_back(std::move(next));
    }
    pddl::RelaxedExploration rx(task, pddl::CostType::Unit);
    std::vector<pddl::ActionId> relaxed;
    std::uint64_t evals = 0;
    std::int64_t sink = 0;
    double start = cpuSeconds();
    while (cpuSeconds() - start < seconds) {
        for (const auto& s : states) {
            sink += rx.hFF(s.data(), relaxed);
            ++evals;
        }
    }
    double rate = double(evals) / (cpuSeconds() - start);
    return sink == -1 ? 0 : rate;
}

} // namespace

CommandSpec benchPddlCommand() {
    CommandSpec spec;
    spec.name = "pddl";
    spec.summary = "task planners over a PDDL suite";
    spec.usage =
        "tamp bench pddl [--suite DIR] [--timeout S] [--planner ff|astar|auto|lama|all] [--json]";
    spec.description =
        "Runs the planners over every problem of the suite (one folder per domain with "
        "domain.pddl, or domain_<problem>.pddl per problem), validates every plan with the "
        "lifted validator, and prints a table and a summary next to REFERENCE.md's figures. "
        "Problems are grounded with state-determined free parameters compiled away "
        "(GroundOptions::compileFreeParameters); plans are validated as resolved steps. "
        "--thesis-library N and --thesis-hampered run generated thesis problems instead; "
        "--speed measures h_FF evaluations per second, blind A* expansions per second and "
        "LM-cut evaluations per second. Every run also reports the start-up figures: the light "
        "tamp and tamp-engine spawned --startup N times on --version and a tiny plan (median "
        "wall and CPU milliseconds, peak memory). --planner anytime reports the first and the "
        "best plan's cost per problem and their totals.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {
        {"suite", "DIR", "benchmark folder (default: the shared benchmarks)"},
        {"timeout", "S", "seconds per problem, grounding included (default 10)"},
        {"memory", "MB", "memory limit of the search per problem (default 4096)"},
        {"planner", "NAME",
         "ff (default), astar (LM-cut), auto (FF then A*), lama (lazy search with h_FF and "
         "landmarks, no EHC), ff-gbfs (FF with the h_FF greedy fallback), astar-blind, anytime "
         "(ff, then cheaper plans until the timeout: first and best cost), all"},
        {"startup", "N",
         "spawn tamp --version / --help / plan / validate on a tiny problem N times: median "
         "wall and peak memory (default 10; 0: skip)"},
        {"domain", "NAME", "only this domain folder", true},
        {"thesis-library", "N", "generated library problem with N cubes", true},
        {"thesis-hampered", "", "the generated 25-cube hampered problem"},
        {"speed", "",
         "h_FF evaluations/s (library-11), blind A* expansions/s, LM-cut evaluations/s"},
        {"emit", "DIR", "also write the generated problems into DIR"},
        {"json", "", "print one JSON object with the figures"},
    };
    spec.run = [](const ParsedArgs& args) {
        std::string suite = args.valueOr("suite", std::string(TS_SHARED_DIR) + "/benchmarks");
        auto timeout = args.seconds("timeout", 10.0);
        auto memory = args.integer("memory", 4096);
        auto startupRuns = args.integer("startup", 10);
        if (!timeout || !memory || !startupRuns) return int(kExitBadInput);
        std::string plannerArg = args.valueOr("planner", "ff");
        std::vector<std::string> planners;
        if (plannerArg == "all")
            planners = {"ff", "astar"};
        else if (plannerArg == "ff" || plannerArg == "astar" || plannerArg == "auto" ||
                 plannerArg == "astar-blind" || plannerArg == "lama" || plannerArg == "ff-gbfs" ||
                 plannerArg == "anytime")
            planners = {plannerArg};
        else {
            std::fprintf(stderr, "tamp bench pddl: unknown planner '%s'\n", plannerArg.c_str());
            return int(kExitBadInput);
        }
        bool json = args.has("json");
        bool verbose = !json;

        std::vector<ProblemSpec> problems;
        std::string thesisDomain = suite + "/tiago-thesis/domain.pddl";
        bool generated = args.has("thesis-library") || args.has("thesis-hampered");
        for (const auto& v : args.values("thesis-library")) {
            int n = std::atoi(v.c_str());
            if (n < 1 || n > 500) {
                std::fprintf(stderr, "tamp bench pddl: --thesis-library expects 1..500\n");
                return int(kExitBadInput);
            }
            ProblemSpec p;
            p.domain = "tiago-thesis-generated";
            p.problem = "library-n" + std::to_string(n) + "-k" + std::to_string(n);
            p.domainPath = thesisDomain;
            p.problemText = libraryProblem(n, n);
            problems.push_back(p);
        }
        if (args.has("thesis-hampered")) {
            ProblemSpec p;
            p.domain = "tiago-thesis-generated";
            p.problem = "hampered-25";
            p.domainPath = thesisDomain;
            p.problemText = hamperedProblem();
            problems.push_back(p);
        }
        if (auto dir = args.value("emit")) {
            for (const auto& p : problems) {
                auto status =
                    core::writeFileAtomic(*dir + "/" + p.problem + ".pddl", p.problemText);
                if (!status) return reportError("bench pddl", status.error());
            }
        }
        if (!generated && !args.has("speed")) {
            if (!fs::is_directory(suite)) {
                std::fprintf(stderr, "tamp bench pddl: no suite folder '%s'\n", suite.c_str());
                return int(kExitBadInput);
            }
            problems = discover(suite, args.values("domain"));
        }

        std::vector<RunResult> results;
        if (verbose && !problems.empty())
            std::printf("%-24s %-36s %-8s %-13s %8s %10s %8s %8s\n", "domain", "problem", "planner",
                        "status", "cost", "expanded", "seconds", "cpu");
        for (const auto& p : problems)
            for (const auto& planner : planners) {
                if (interruptToken().cancelled()) break;
                RunResult r = runOne(p, planner, *timeout, std::size_t(*memory));
                if (verbose) {
                    std::printf("%-24s %-36s %-8s %-13s %8s %10llu %8.2f %8.2f%s%s\n",
                                r.domain.c_str(), r.problem.c_str(), r.planner.c_str(),
                                r.status.c_str(), r.solved ? std::to_string(r.cost).c_str() : "-",
                                static_cast<unsigned long long>(r.expanded), r.seconds,
                                r.cpuSeconds, r.note.empty() ? "" : "  ", r.note.c_str());
                    std::fflush(stdout);
                }
                results.push_back(r);
            }

        // Summary per domain and planner, next to the reference.
        auto reference = readReference(suite + "/REFERENCE.md");
        struct Row {
            int total = 0, solved = 0, refFF = 0, refLama = 0, refAstar = 0, solvedOfFF = 0;
            std::vector<double> times, refFFTimes, refLamaTimes, refAstarTimes;
        };
        std::map<std::pair<std::string, std::string>, Row> rows; // (planner, domain)
        std::vector<std::string> domainOrder;
        for (const auto& r : results) {
            if (std::find(domainOrder.begin(), domainOrder.end(), r.domain) == domainOrder.end())
                domainOrder.push_back(r.domain);
            Row& row = rows[{r.planner, r.domain}];
            ++row.total;
            if (r.solved) {
                ++row.solved;
                row.times.push_back(r.seconds);
            }
            auto it = reference.find({r.domain, r.problem});
            if (it != reference.end()) {
                const Reference& ref = it->second;
                if (ref.ff >= 0) {
                    ++row.refFF;
                    row.refFFTimes.push_back(ref.ff);
                    if (r.solved) ++row.solvedOfFF;
                }
                if (ref.lama >= 0) {
                    ++row.refLama;
                    row.refLamaTimes.push_back(ref.lama);
                }
                if (ref.astar >= 0) {
                    ++row.refAstar;
                    row.refAstarTimes.push_back(ref.astar);
                }
            }
        }

        // Speed figures.
        double evalsPerSecond = -1, blindRate = -1;
        std::uint64_t blindExpanded = 0, lmcutEvaluated = 0;
        double lmcutRate = -1;
        std::string blindProblem;
        if (args.has("speed")) {
            ProblemSpec lib{"tiago-thesis", "library-n11-k11.pddl", thesisDomain,
                            suite + "/tiago-thesis/library-n11-k11.pddl", ""};
            auto loaded = load(lib, 60);
            if (loaded) {
                pddl::SearchOptions o;
                o.timeoutSeconds = 30;
                pddl::SearchResult s = pddl::search(loaded->task, o);
                if (s.status == pddl::SearchStatus::Solved)
                    evalsPerSecond = ffEvalsPerSecond(loaded->task, s.plan, 2.0);
            } else {
                std::fprintf(stderr, "tamp bench pddl: %s\n", loaded.error().format().c_str());
            }
            ProblemSpec mid{"driverlog", "p07.pddl", suite + "/driverlog/domain.pddl",
                            suite + "/driverlog/p07.pddl", ""};
            blindProblem = "driverlog/p07.pddl";
            auto midTask = load(mid, 60);
            if (midTask) {
                pddl::SearchOptions o;
                o.planner = pddl::PlannerKind::AStar;
                o.heuristic = pddl::HeuristicKind::Blind;
                o.timeoutSeconds = 5;
                o.memoryLimitMB = 3000;
                double cpu = cpuSeconds();
                pddl::SearchResult s = pddl::search(midTask->task, o);
                cpu = cpuSeconds() - cpu;
                blindExpanded = s.stats.expanded;
                blindRate = double(s.stats.expanded) / std::max(1e-9, cpu);
            }
            // LM-cut evaluations per second: A* on storage p14 (about 100,000 evaluations to
            // the optimal plan), for at most 5 s.
            ProblemSpec storage{"storage", "p14.pddl", suite + "/storage/domain.pddl",
                                suite + "/storage/p14.pddl", ""};
            auto storageTask = load(storage, 60);
            if (storageTask) {
                pddl::SearchOptions o;
                o.planner = pddl::PlannerKind::AStar;
                o.heuristic = pddl::HeuristicKind::LmCut;
                o.timeoutSeconds = 5;
                double cpu = cpuSeconds();
                pddl::SearchResult s = pddl::search(storageTask->task, o);
                cpu = cpuSeconds() - cpu;
                lmcutEvaluated = s.stats.evaluated;
                lmcutRate = double(s.stats.evaluated) / std::max(1e-9, cpu);
            }
        }

        const std::vector<StartupCase> startup = measureStartup(int(*startupRuns));
        // Planner anytime: the first plans' total cost against the best plans' over the
        // problems solved.
        std::int64_t firstTotal = 0, bestTotal = 0;
        int anytimeSolved = 0, anytimeImproved = 0;
        for (const auto& r : results)
            if (r.planner == "anytime" && r.solved && r.firstCost >= 0) {
                ++anytimeSolved;
                firstTotal += r.firstCost;
                bestTotal += r.cost;
                anytimeImproved += r.cost < r.firstCost;
            }

        if (json) {
            core::Json out{{"suite", suite}, {"timeout", *timeout}};
            out["startup"] = startupJson(startup);
            if (anytimeSolved > 0)
                out["anytime"] = {{"solved", anytimeSolved},
                                  {"improved", anytimeImproved},
                                  {"first_cost_total", firstTotal},
                                  {"best_cost_total", bestTotal}};
            core::Json& list = out["results"] = core::Json::array();
            for (const auto& r : results)
                list.push_back({{"domain", r.domain},
                                {"problem", r.problem},
                                {"planner", r.planner},
                                {"status", r.status},
                                {"solved", r.solved},
                                {"cost", r.cost},
                                {"length", r.length},
                                {"expanded", r.expanded},
                                {"evaluated", r.evaluated},
                                {"seconds", r.seconds},
                                {"ground_seconds", r.groundSeconds},
                                {"cpu_seconds", r.cpuSeconds},
                                {"engine", r.engine},
                                {"first_cost", r.firstCost},
                                {"first_length", r.firstLength},
                                {"plans", r.plans}});
            core::Json& summary = out["summary"] = core::Json::array();
            for (const auto& planner : planners)
                for (const auto& d : domainOrder) {
                    const Row& row = rows[{planner, d}];
                    summary.push_back({{"planner", planner},
                                       {"domain", d},
                                       {"solved", row.solved},
                                       {"total", row.total},
                                       {"median_seconds", median(row.times)},
                                       {"ref_ff_solved", row.refFF},
                                       {"solved_of_ff", row.solvedOfFF},
                                       {"ref_ff_median", median(row.refFFTimes)},
                                       {"ref_lama_solved", row.refLama},
                                       {"ref_lama_median", median(row.refLamaTimes)},
                                       {"ref_astar_solved", row.refAstar}});
                }
            out["hff_evals_per_second"] = evalsPerSecond;
            out["blind_expansions_per_second"] = blindRate;
            out["blind_problem"] = blindProblem;
            out["blind_expanded"] = blindExpanded;
            out["lmcut_evals_per_second"] = lmcutRate;
            out["lmcut_evaluated"] = lmcutEvaluated;
            std::printf("%s\n", core::dumpJson(out).c_str());
            return int(kExitOk);
        }
        if (!results.empty()) {
            std::printf("\n%-10s %-24s %8s %8s | %8s %8s | %8s %8s | %8s\n", "planner", "domain",
                        "solved", "median", "ff", "ff med", "lama", "lama med", "astar");
            for (const auto& planner : planners) {
                int total = 0, solved = 0, refFF = 0, refLama = 0, refAstar = 0, ofFF = 0;
                for (const auto& d : domainOrder) {
                    const Row& row = rows[{planner, d}];
                    std::printf("%-10s %-24s %4d/%-3d %8s | %8d %8s | %8d %8s | %8d\n",
                                planner.c_str(), d.c_str(), row.solved, row.total,
                                fmt(median(row.times)).c_str(), row.refFF,
                                fmt(median(row.refFFTimes)).c_str(), row.refLama,
                                fmt(median(row.refLamaTimes)).c_str(), row.refAstar);
                    total += row.total;
                    solved += row.solved;
                    refFF += row.refFF;
                    refLama += row.refLama;
                    refAstar += row.refAstar;
                    ofFF += row.solvedOfFF;
                }
                std::printf("%-10s %-24s %4d/%-3d %8s | %8d %8s | %8d %8s | %8d\n", planner.c_str(),
                            "total", solved, total, "", refFF, "", refLama, "", refAstar);
                std::printf("%-10s solves %d of the %d problems FF solves\n", planner.c_str(), ofFF,
                            refFF);
            }
        }
        if (anytimeSolved > 0)
            std::printf("\nanytime: %d solved, %d improved; total cost %lld (first plans) -> %lld "
                        "(best, %.1f %% lower)\n",
                        anytimeSolved, anytimeImproved, static_cast<long long>(firstTotal),
                        static_cast<long long>(bestTotal),
                        firstTotal > 0 ? 100.0 * double(firstTotal - bestTotal) / double(firstTotal)
                                       : 0.0);
        if (!startup.empty()) {
            std::printf("\n%-24s %5s %10s %9s %8s %14s %11s\n", "start-up", "runs", "median ms",
                        "max ms", "cpu ms", "median RSS MB", "max RSS MB");
            for (const auto& c : startup)
                std::printf("%-24s %5d %10.2f %9.2f %8.2f %14.1f %11.1f\n", c.name.c_str(), c.runs,
                            c.medianMs, c.maxMs, c.medianCpuMs, c.medianRssMB, c.maxRssMB);
        }
        if (args.has("speed")) {
            std::printf("\nh_FF evaluations per CPU second (library-n11-k11): %.0f\n",
                        evalsPerSecond);
            std::printf("blind A* expansions per CPU second (%s): %.0f (%llu expanded)\n",
                        blindProblem.c_str(), blindRate,
                        static_cast<unsigned long long>(blindExpanded));
            std::printf("A* + LM-cut evaluations per CPU second (storage/p14.pddl): %.0f (%llu "
                        "evaluated)\n",
                        lmcutRate, static_cast<unsigned long long>(lmcutEvaluated));
        }
        return int(kExitOk);
    };
    return spec;
}

} // namespace ts::cli
