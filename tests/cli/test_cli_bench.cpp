// SPDX-License-Identifier: Apache-2.0
// Issue 17 through the built `tamp`: the execution metrics of `tamp solve` (record and
// table), and a sharded `tamp bench tamp` sweep run through GNU parallel and put together by
// `tamp bench merge` (both forwarded by the light front end to tamp-engine).
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "../support/tamp_cli.h"
#include "core/json.h"
#include "core/text_file.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string out; // stdout
    std::string err; // stderr
};

/// Runs a shell command line; stdout and stderr apart.
CliRun shell(const std::string& line) {
    static int n = 0;
    const fs::path errFile =
        fs::temp_directory_path() /
        ("ts_cli_bench_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".err");
    CliRun r;
    FILE* pipe = ::popen((line + " 2>" + errFile.string()).c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (std::size_t got = std::fread(buf.data(), 1, buf.size(), pipe))
        r.out.append(buf.data(), got);
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (auto text = ts::core::readTextFile(errFile.string())) r.err = *text;
    fs::remove(errFile);
    return r;
}

CliRun tamp(const std::string& args) {
    return shell(std::string(TS_TAMP_EXE) + " " + args);
}

const std::string kTabletop = std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml";

fs::path freshDir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("ts_cli_bench_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::vector<ts::core::Json> jsonLines(const fs::path& file) {
    std::vector<ts::core::Json> out;
    auto text = ts::core::readTextFile(file.string());
    EXPECT_TRUE(text) << file;
    if (!text) return out;
    std::size_t at = 0;
    while (at < text->size()) {
        std::size_t end = text->find('\n', at);
        if (end == std::string::npos) end = text->size();
        auto j = ts::core::parseJson(text->substr(at, end - at), file.string());
        EXPECT_TRUE(j) << file << ": " << (j ? "" : j.error().format());
        if (j) out.push_back(std::move(*j));
        at = end + 1;
    }
    return out;
}

/// The figures without those that measure compute time (they differ from run to run).
// Sanitizer builds run IK and RRT several times slower, so a CPU-time safety cap may end one
// run's search and not another's: there the motion figures of two runs of one seed can differ.
using ts::test::kMotionReproducible;

/// `j` without wall/CPU timings, and without the motion figures where they are not
/// reproducible (sanitizer builds); the task-level outcome always stays.
ts::core::Json withoutTimings(ts::core::Json j) {
    if (j.is_object()) {
        for (const char* key : {"compute", "solver", "computeMedian", "computeP10", "computeP90",
                                "computeMax", "solverMedian"})
            j.erase(key);
        if (!kMotionReproducible)
            for (const char* key : {"metrics", "executionMedian", "executionP90",
                                    "baseTravelMedian", "baseTravelP90", "durationOverBoundMedian"})
                j.erase(key);
        for (auto& [key, value] : j.items())
            value = withoutTimings(value);
    } else if (j.is_array()) {
        for (auto& value : j)
            value = withoutTimings(value);
    }
    return j;
}

TEST(CliBench, SolveWritesTheExecutionMetricsIntoTheRecordAndTheTable) {
    const fs::path dir = freshDir("solve");
    const fs::path record = dir / "run.json";
    const CliRun r = tamp("solve " + kTabletop + " --timeout 120 --record " + record.string());
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    for (const char* row :
         {"duration (s)", "base travel (m)", "base rotation (rad)", "arm path length (rad)",
          "base moves", "lower bound (s)", "duration / lower bound"})
        EXPECT_NE(r.out.find(row), std::string::npos) << row << "\n" << r.out;
    auto text = ts::core::readTextFile(record.string());
    ASSERT_TRUE(text);
    auto j = ts::core::parseJson(*text, record.string());
    ASSERT_TRUE(j) << j.error().format();
    ASSERT_TRUE(j->contains("metrics")) << *text;
    const auto& m = (*j)["metrics"];
    const double duration = m.value("duration", -1.0);
    const double bound = m.value("lowerBound", -1.0);
    EXPECT_DOUBLE_EQ(duration, (*j)["totals"].value("trajectoryDuration", -2.0));
    EXPECT_GT(m.value("baseTravel", 0.0), 0.0);
    EXPECT_GT(m.value("baseRotation", 0.0), 0.0);
    EXPECT_GT(m.value("armPathLength", 0.0), 0.0);
    EXPECT_GE(m.value("baseMoves", 0), 1);
    EXPECT_GE(m.value("gripperEvents", 0), 2); // a pick and a place at least
    EXPECT_GT(m.value("lowerBoundBase", 0.0), 0.0);
    EXPECT_GT(m.value("lowerBoundArm", 0.0), 0.0);
    // The torso may move while the base drives: the bound is the larger of base and arm in
    // turn and every arm move with the torso.
    EXPECT_NEAR(bound,
                std::max(m.value("lowerBoundBase", 0.0) + m.value("lowerBoundArm", 0.0),
                         m.value("lowerBoundArmAll", 0.0)),
                1e-9);
    EXPECT_GT(m.value("lowerBoundArmAll", 0.0), 0.0);
    EXPECT_GT(bound, 0.0);
    EXPECT_LE(bound, duration);
    EXPECT_NEAR(m.value("durationOverBound", 0.0), duration / bound, 1e-9);
    // The table shows the record's figures.
    char line[128];
    std::snprintf(line, sizeof line, "%-28s %10.3f", "duration (s)", duration);
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
    std::snprintf(line, sizeof line, "%-28s %10.3f", "lower bound (s)", bound);
    EXPECT_NE(r.out.find(line), std::string::npos) << line << "\n" << r.out;
    fs::remove_all(dir);
}

// GNU parallel is a dependency (scripts/setup-deps installs it): missing, this fails.
TEST(CliBench, ShardsRunThroughGnuParallelPartitionTheGridAndMergeToOneRunsFigures) {
    ASSERT_EQ(shell("command -v parallel").code, 0)
        << "GNU parallel is not installed: scripts/setup-deps installs it (Debian 'parallel')";
    const fs::path dir = freshDir("sweep");
    const std::string sweep = "bench tamp --world " + kTabletop + " --seeds 4 --timeout 120";

    // One unsharded run, its lines and its figures.
    const CliRun whole = tamp(sweep + " --jsonl " + (dir / "whole.jsonl").string() + " --json");
    ASSERT_EQ(whole.code, 0) << whole.err;
    auto wholeJson = ts::core::parseJson(whole.out);
    ASSERT_TRUE(wholeJson) << whole.out;

    // Two shards at once through GNU parallel, each writing its own file.
    const CliRun par =
        shell("parallel --will-cite --halt now,fail=1 -j 2 " + std::string(TS_TAMP_EXE) + " " +
              sweep + " --shard {}/2 --jsonl " + (dir / "shard-{}.jsonl").string() + " ::: 1 2");
    ASSERT_EQ(par.code, 0) << par.out << par.err;

    // The shards partition the grid: each (world, seed) exactly once, run i in shard i mod 2.
    std::map<std::pair<std::string, long long>, int> count;
    std::map<long long, ts::core::Json> sharded;
    for (int k : {1, 2}) {
        const auto lines = jsonLines(dir / ("shard-" + std::to_string(k) + ".jsonl"));
        EXPECT_EQ(lines.size(), 2u) << "shard " << k;
        for (const auto& j : lines) {
            const long long seed = j.value("seed", 0LL);
            ++count[{j.value("world", ""), seed}];
            EXPECT_EQ(j.value("index", -1LL) % 2, k - 1) << j.dump();
            EXPECT_EQ(j.value("index", -1LL), seed - 1) << j.dump();
            sharded[seed] = j;
        }
    }
    ASSERT_EQ(count.size(), 4u);
    for (long long seed = 1; seed <= 4; ++seed)
        EXPECT_EQ((count[{kTabletop, seed}]), 1) << "seed " << seed;

    // Each sharded run is the unsharded one, timings aside.
    const auto wholeLines = jsonLines(dir / "whole.jsonl");
    ASSERT_EQ(wholeLines.size(), 4u);
    for (const auto& j : wholeLines) {
        const long long seed = j.value("seed", 0LL);
        ASSERT_TRUE(sharded.contains(seed)) << seed;
        for (const char* key : {"success", "outcome", "planLength", "iterations", "metrics"})
            EXPECT_TRUE(j.contains(key)) << key;
        EXPECT_EQ(withoutTimings(sharded[seed]), withoutTimings(j)) << "seed " << seed;
    }

    // Merged, the shards give the unsharded figures (timings aside), as JSON and as a table.
    const std::string shards =
        (dir / "shard-2.jsonl").string() + " " + (dir / "shard-1.jsonl").string();
    const CliRun merged = tamp("bench merge " + shards + " --json");
    ASSERT_EQ(merged.code, 0) << merged.err;
    EXPECT_TRUE(merged.err.empty()) << merged.err; // no shard missing
    auto mergedJson = ts::core::parseJson(merged.out);
    ASSERT_TRUE(mergedJson) << merged.out;
    EXPECT_EQ(withoutTimings(*mergedJson), withoutTimings(*wholeJson)) << merged.out << "\n"
                                                                       << whole.out;
    const auto& w = (*wholeJson)["worlds"].at(0);
    for (const char* key : {"executionMedian", "executionP90", "baseTravelMedian", "baseTravelP90",
                            "durationOverBoundMedian"})
        EXPECT_TRUE(w.contains(key)) << key;
    if (w.value("solved", 0) > 0) {
        EXPECT_GT(w.value("executionMedian", 0.0), 0.0);
        EXPECT_GT(w.value("baseTravelMedian", 0.0), 0.0);
        EXPECT_GE(w.value("durationOverBoundMedian", 0.0), 1.0);
    }
    const CliRun table = tamp("bench merge " + shards);
    ASSERT_EQ(table.code, 0) << table.err;
    EXPECT_NE(table.out.find("exec s"), std::string::npos) << table.out;
    EXPECT_NE(table.out.find("travel m"), std::string::npos) << table.out;
    EXPECT_NE(table.out.find(kTabletop), std::string::npos) << table.out;

    // Only one shard: merged, but the missing runs are reported.
    const CliRun half = tamp("bench merge " + (dir / "shard-1.jsonl").string());
    EXPECT_EQ(half.code, 0) << half.err;
    EXPECT_NE(half.err.find("has 2 of 4 runs"), std::string::npos) << half.err;
    fs::remove_all(dir);
}

TEST(CliBench, MergeRefusesMalformedLinesAndRepeatedRunsWithFileAndLine) {
    const fs::path dir = freshDir("merge");
    const std::string good =
        R"({"benchmark": "tamp", "index": 0, "seeds": 2, "world": "w", "seed": 1, )"
        R"("success": true, "outcome": "solved", "message": "", "compute": 1.5, "solver": 0.5, )"
        R"("iterations": 1, "planLength": 4, "metrics": {"duration": 30, "baseTravel": 4}})";
    const auto write = [&](const std::string& name, const std::string& text) {
        const fs::path p = dir / name;
        EXPECT_TRUE(ts::core::writeFileAtomic(p.string(), text));
        return p.string();
    };
    const std::string a = write("a.jsonl", good + "\n\n");
    {
        const CliRun r = tamp("bench merge " + a + " --json");
        ASSERT_EQ(r.code, 0) << r.err;
        auto j = ts::core::parseJson(r.out);
        ASSERT_TRUE(j) << r.out;
        EXPECT_EQ(j->value("seeds", 0), 2);
        const auto& w = (*j)["worlds"].at(0);
        EXPECT_EQ(w.value("runs", 0), 1);
        EXPECT_EQ(w.value("executionMedian", 0.0), 30.0);
        EXPECT_EQ(w.value("baseTravelMedian", 0.0), 4.0);
        EXPECT_NE(r.err.find("world 'w' has 1 of 2 runs"), std::string::npos) << r.err;
    }
    std::string noSeed = good;
    noSeed.replace(noSeed.find(R"("seed": 1)"), 9, R"("seed": "1")");
    const std::string bad = write("bad.jsonl", good + "\n{\"benchmark\": \"tamp\", \n" + noSeed +
                                                   "\n[1, 2]\n{\"benchmark\": 7}\n");
    {
        const CliRun r = tamp("bench merge " + bad);
        EXPECT_EQ(r.code, 1) << r.out;
        EXPECT_TRUE(r.out.empty()) << r.out;
        EXPECT_NE(r.err.find("bad.jsonl:2:"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("error: not a JSON line"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("bad.jsonl:3: error: \"seed\" is missing or not an integer"),
                  std::string::npos)
            << r.err;
        EXPECT_NE(r.err.find("bad.jsonl:4: error: not a JSON object"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("bad.jsonl:5: error: not a `tamp bench tamp` run"), std::string::npos)
            << r.err;
    }
    {
        const std::string again = write("again.jsonl", "\n" + good + "\n");
        const CliRun r = tamp("bench merge " + a + " " + again);
        EXPECT_EQ(r.code, 1) << r.out;
        EXPECT_NE(r.err.find("again.jsonl:2: error: a second run of world 'w' seed 1 (the first "
                             "is at " +
                             a + ":1)"),
                  std::string::npos)
            << r.err;
    }
    {
        const CliRun r = tamp("bench merge " + (dir / "missing.jsonl").string());
        EXPECT_EQ(r.code, 1);
        EXPECT_NE(r.err.find("missing.jsonl"), std::string::npos) << r.err;
        EXPECT_EQ(tamp("bench merge").code, 1);
    }
    fs::remove_all(dir);
}

TEST(CliBench, ShardMustBeKOfNWithOneBasedK) {
    for (const char* shard : {"0/2", "3/2", "1/0", "a/b", "1", "1/2/3", "/2", "1/", "1/2x"}) {
        const CliRun r =
            tamp(std::string("bench tamp --world ") + kTabletop + " --seeds 1 --shard " + shard);
        EXPECT_EQ(r.code, 1) << shard << "\n" << r.err;
        EXPECT_NE(r.err.find("--shard expects K/N with whole numbers 1 <= K <= N"),
                  std::string::npos)
            << shard << "\n"
            << r.err;
        EXPECT_EQ(r.err.find(" seed 1:"), std::string::npos) << shard << ": it ran\n" << r.err;
    }
    const CliRun both = tamp("bench tamp --world " + kTabletop + " --json --jsonl -");
    EXPECT_EQ(both.code, 1);
    EXPECT_NE(both.err.find("standard output"), std::string::npos) << both.err;
    const CliRun unwritable =
        tamp("bench tamp --world " + kTabletop + " --jsonl /nonexistent/dir/runs.jsonl");
    EXPECT_EQ(unwritable.code, 1);
    EXPECT_NE(unwritable.err.find("cannot write /nonexistent/dir/runs.jsonl"), std::string::npos)
        << unwritable.err;
    // A shard beyond the grid has nothing to run; its file is empty.
    const fs::path dir = freshDir("empty");
    const CliRun none = tamp("bench tamp --world " + kTabletop + " --seeds 1 --shard 2/3 --jsonl " +
                             (dir / "none.jsonl").string());
    EXPECT_EQ(none.code, 0) << none.err;
    EXPECT_TRUE(fs::exists(dir / "none.jsonl"));
    EXPECT_EQ(fs::file_size(dir / "none.jsonl"), 0u);
    fs::remove_all(dir);
}

} // namespace
