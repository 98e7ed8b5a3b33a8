// SPDX-License-Identifier: Apache-2.0
// The shared benchmark suite (TS_SHARED_DIR/benchmarks, read in place, never copied):
// every domain and problem parses, round-trips through the writer, and grounds into a
// well-formed task. Skipped when the folder is absent. Label: benchmarks.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "pddl/grounder.h"
#include "pddl/parser.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/validator.h"
#include "pddl/writer.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

namespace fs = std::filesystem;

void expectWellFormed(const GroundTask& t) {
    const auto n = FactId(t.facts.size());
    auto ok = [&](const std::vector<FactId>& v) {
        return std::is_sorted(v.begin(), v.end()) &&
               std::adjacent_find(v.begin(), v.end()) == v.end() &&
               std::all_of(v.begin(), v.end(), [&](FactId f) { return f >= 0 && f < n; });
    };
    EXPECT_TRUE(ok(t.init));
    EXPECT_TRUE(ok(t.goal));
    for (const auto& c : t.goalClauses)
        EXPECT_TRUE(ok(c) && c.size() >= 2);
    for (const auto& a : t.actions) {
        EXPECT_TRUE(ok(a.pre) && ok(a.add) && ok(a.del)) << a.name;
        for (const auto& c : a.clauses)
            EXPECT_TRUE(ok(c)) << a.name;
        for (const auto& e : a.effects)
            EXPECT_TRUE(ok(e.condition) && ok(e.add) && ok(e.del));
        EXPECT_GE(a.cost, 0);
    }
    EXPECT_EQ(t.stats.actions, t.actions.size());
    EXPECT_EQ(t.stats.facts, t.facts.size());
}

// Every (domain, problem) pair of the suite in name order: a folder's problems use its
// domain.pddl, or domain_<problem>.pddl where each problem has its own.
struct SuiteProblem {
    fs::path dir;
    fs::path domain;
    fs::path problem;
};

std::vector<SuiteProblem> suiteProblems(const fs::path& root) {
    std::vector<SuiteProblem> out;
    std::vector<fs::path> dirs;
    for (const auto& e : fs::directory_iterator(root))
        if (e.is_directory()) dirs.push_back(e.path());
    std::sort(dirs.begin(), dirs.end());
    for (const auto& dir : dirs) {
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".pddl") files.push_back(e.path());
        std::sort(files.begin(), files.end());
        for (const auto& f : files) {
            const std::string name = f.filename().string();
            if (name.rfind("domain", 0) == 0) continue;
            fs::path domainPath = dir / "domain.pddl";
            if (!fs::exists(domainPath)) domainPath = dir / ("domain_" + name);
            out.push_back({dir, domainPath, f});
        }
    }
    return out;
}

TEST(PddlBenchmarks, EveryDomainAndProblemParsesRoundTripsAndGrounds) {
    const fs::path root(testing::benchmarksDir());
    if (!fs::exists(root)) GTEST_SKIP() << root << " not present";
    std::size_t problems = 0;
    for (const auto& [dir, domainPath, f] : suiteProblems(root)) {
        const std::string name = f.filename().string();
        SCOPED_TRACE(f.string());
        auto d = parseDomainFile(domainPath.string());
        ASSERT_TRUE(d.has_value()) << d.error().format();
        auto p = parseProblemFile(f.string(), *d);
        ASSERT_TRUE(p.has_value()) << p.error().format();
        auto d2 = parseDomain(writeDomain(*d), "printed");
        ASSERT_TRUE(d2.has_value()) << d2.error().format();
        EXPECT_TRUE(*d2 == *d);
        auto p2 = parseProblem(writeProblem(*p), "printed", *d2);
        ASSERT_TRUE(p2.has_value()) << p2.error().format();
        EXPECT_TRUE(*p2 == *p);
        auto t = ground(*d, *p, core::Deadline(60.0));
        if (!t && t.error().code == core::ErrorCode::Limit) {
            // caldera p12/p15: hundreds of thousands of ground actions.
            std::printf("%-28s %-44s grounding exceeds the time limit\n",
                        dir.filename().string().c_str(), name.c_str());
            continue;
        }
        ASSERT_TRUE(t.has_value()) << t.error().format();
        expectWellFormed(*t);
        std::printf("%-28s %-44s %8zu actions %7zu facts %8.3f s\n",
                    dir.filename().string().c_str(), name.c_str(), t->stats.actions, t->stats.facts,
                    t->stats.seconds);
        ++problems;
    }
    EXPECT_GT(problems, 0u);
}

// Every plan the FF-style planner finds within a short limit is valid under the lifted
// validator (free parameters compiled, steps resolved). TS_PDDL_BENCH_TIMEOUT overrides the
// seconds per problem (default 5).
TEST(PddlBenchmarks, EveryPlanFoundValidates) {
    const fs::path root(testing::benchmarksDir());
    if (!fs::exists(root)) GTEST_SKIP() << root << " not present";
    double timeout = 5.0;
    if (const char* env = std::getenv("TS_PDDL_BENCH_TIMEOUT")) timeout = std::atof(env);
    std::size_t solved = 0, total = 0;
    for (const auto& [dir, domainPath, f] : suiteProblems(root)) {
        SCOPED_TRACE(f.string());
        auto d = parseDomainFile(domainPath.string());
        ASSERT_TRUE(d.has_value()) << d.error().format();
        auto p = parseProblemFile(f.string(), *d);
        ASSERT_TRUE(p.has_value()) << p.error().format();
        ++total;
        GroundOptions go;
        go.compileFreeParameters = true;
        auto t = ground(*d, *p, core::Deadline(timeout), go);
        if (!t) {
            EXPECT_EQ(t.error().code, core::ErrorCode::Limit) << t.error().format();
            continue;
        }
        SearchOptions o;
        o.timeoutSeconds = std::max(0.1, timeout - t->stats.seconds);
        SearchResult r = search(*t, o);
        if (r.status != SearchStatus::Solved) continue;
        ++solved;
        std::vector<PlanStep> steps;
        for (const auto& step : r.steps) {
            auto parsed = parseStep(step);
            ASSERT_TRUE(parsed.has_value()) << step;
            steps.push_back(*parsed);
        }
        ValidationReport report = validatePlan(*d, *p, steps);
        EXPECT_TRUE(report.valid) << report.summary();
        if (!t->unitCost) {
            EXPECT_EQ(report.cost, r.cost);
        } else {
            EXPECT_EQ(report.cost, std::int64_t(steps.size()));
        }
    }
    std::printf("solved and validated %zu of %zu problems at %.1f s each\n", solved, total,
                timeout);
    EXPECT_GT(solved, 0u);
}

} // namespace
} // namespace ts::pddl
