// SPDX-License-Identifier: Apache-2.0
// The option contract of the `tamp` CLI, table-driven: every option that README and
// `tamp COMMAND --help` document is listed with its value name, is accepted, and keeps its
// meaning; bad options and bad values are exit 1 with a message naming the option; every
// `--json` output parses (nlohmann-json) and has the documented keys.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/json.h"
#include "core/text_file.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string out; // stdout
    std::string err; // stderr
};

CliRun tamp(const std::string& args) {
    static int n = 0;
    const fs::path errFile =
        fs::temp_directory_path() /
        ("ts_cli_options_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".err");
    const std::string cmd = std::string(TS_TAMP_EXE) + " " + args + " 2>" + errFile.string();
    CliRun r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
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

std::string source(const std::string& rel) {
    return std::string(TS_SOURCE_DIR) + "/" + rel;
}

const std::string kHanoiDomain = source("tests/pddl/data/hanoi-domain.pddl");
const std::string kHanoi = source("tests/pddl/data/hanoi-3.pddl");
const std::string kTabletop = source("worlds/tabletop.xml");
const std::string kMissing = "/nonexistent/dir/missing-file";

struct Documented {
    const char* command; ///< "plan", "bench ik"
    const char* option;  ///< without "--"
    const char* value;   ///< the value name in --help; "" for a flag
};

// Every option of every subcommand, as README's usage lines and --help name them.
const std::vector<Documented> kOptions = {
    {"plan", "planner", "ff|astar|auto|lama"},
    {"plan", "heuristic", "lmcut|hmax|blind"},
    {"plan", "optimal", ""},
    {"plan", "timeout", "S"},
    {"plan", "memory", "MB"},
    {"plan", "out", "FILE"},
    {"plan", "json", ""},
    {"validate", "json", ""},
    {"solve", "goal", "ATOM"},
    {"solve", "seed", "N"},
    {"solve", "optimal", ""},
    {"solve", "timeout", "S"},
    {"solve", "export-pddl", "DIR"},
    {"solve", "record", "FILE"},
    {"solve", "quiet", ""},
    {"render", "out", "FILE.png"},
    {"render", "size", "WxH"},
    {"render", "view", "NAME"},
    {"render", "samples", "N"},
    {"render", "labels", ""},
    {"render", "no-robot", ""},
    {"render", "no-shadows", ""},
    {"render", "no-grid", ""},
    {"render", "record", "FILE.json"},
    {"render", "time", "T"},
    {"export-pddl", "out", "DIR"},
    {"export-pddl", "goal", "ATOM"},
    {"export-pddl", "seed", "N"},
    {"export-pddl", "iteration", "K"},
    {"export-pddl", "optimal", ""},
    {"export-pddl", "timeout", "S"},
    {"export-ros", "out", "DIR"},
    {"export-ros", "frame", "ID"},
    // The user's robot (issue 18) on every command that loads one.
    {"check", "robot", "URDF"},
    {"check", "srdf", "SRDF"},
    {"check", "package-path", "DIR"},
    {"solve", "robot", "URDF"},
    {"solve", "srdf", "SRDF"},
    {"solve", "package-path", "DIR"},
    {"render", "robot", "URDF"},
    {"export-pddl", "robot", "URDF"},
    {"export-ros", "robot", "URDF"},
    {"bench tamp", "robot", "URDF"},
    {"bench pddl", "suite", "DIR"},
    {"bench pddl", "timeout", "S"},
    {"bench pddl", "memory", "MB"},
    {"bench pddl", "planner", "NAME"},
    {"bench pddl", "domain", "NAME"},
    {"bench pddl", "thesis-library", "N"},
    {"bench pddl", "thesis-hampered", ""},
    {"bench pddl", "speed", ""},
    {"bench pddl", "emit", "DIR"},
    {"bench pddl", "json", ""},
    {"bench collision", "json", ""},
    {"bench collision", "world", "FILE"},
    {"bench collision", "iterations", "N"},
    {"bench ik", "json", ""},
    {"bench ik", "targets", "N"},
    {"bench ik", "wb-targets", "N"},
    {"bench ik", "seed", "S"},
    {"bench motion", "json", ""},
    {"bench motion", "world", "FILE"},
    {"bench motion", "seed", "N"},
    {"bench motion", "queries", "N"},
    {"bench motion", "base-queries", "N"},
    {"bench motion", "planner", "NAME"},
    {"bench motion", "time-limit", "S"},
    {"bench motion", "resolution", "RAD"},
    {"bench motion", "smoothing", "MODE"},
    {"bench tamp", "world", "NAME"},
    {"bench tamp", "seeds", "N"},
    {"bench tamp", "timeout", "S"},
    {"bench tamp", "json", ""},
    {"bench tamp", "shard", "K/N"},
    {"bench tamp", "jsonl", "FILE"},
    {"bench merge", "json", ""},
    {"bench render", "world", "FILE"},
    {"bench render", "size", "WxH"},
    {"bench render", "frames", "N"},
    {"bench render", "samples", "N"},
    {"bench render", "json", ""},
};

TEST(CliOptions, HelpListsEveryDocumentedOptionWithItsValueName) {
    for (const auto& o : kOptions) {
        const CliRun r = tamp(std::string(o.command) + " --help");
        ASSERT_EQ(r.code, 0) << o.command;
        EXPECT_NE(r.out.find(std::string("Usage: tamp ") + o.command), std::string::npos)
            << o.command << "\n"
            << r.out;
        const std::string shown = std::string("--") + o.option + (*o.value ? " " : "") + o.value;
        const auto at = r.out.find("  " + shown);
        ASSERT_NE(at, std::string::npos) << o.command << ": " << shown << "\n" << r.out;
        const char after = r.out[at + 2 + shown.size()];
        EXPECT_TRUE(after == ' ' || after == '\n') << o.command << ": " << shown << "\n" << r.out;
        EXPECT_NE(r.out.find("70  internal error"), std::string::npos) << o.command;
    }
}

TEST(CliOptions, ReadmeUsageLinesParse) {
    // README: "tamp COMMAND ... [options]": each line's options are accepted; the missing
    // files then make it exit 1 naming the file (not the option).
    const std::vector<std::string> lines = {
        "plan " + kMissing + " " + kMissing +
            " --planner astar --heuristic hmax --timeout 5 --json",
        "validate " + kMissing + " " + kMissing + " " + kMissing,
        "check " + kMissing,
        "solve " + kMissing +
            " --goal '(attached_to cube1 table-2)' --goal '(attached_to cylinder1 table-2)'"
            " --seed 3 --optimal --timeout 30 --record /tmp/ts-cli-never.json",
        "render " + kMissing + " --out /tmp/ts-cli-never.png --size 1280x720 --view top",
        "export-pddl " + kMissing + " --out /tmp/ts-cli-never --seed 3 --iteration 2",
        "export-ros " + kMissing + " --out /tmp/ts-cli-never --frame odom",
        "bench collision --world " + kMissing + " --json",
    };
    for (const auto& line : lines) {
        const CliRun r = tamp(line);
        EXPECT_EQ(r.code, 1) << line << "\n" << r.err;
        EXPECT_NE(r.err.find("missing-file"), std::string::npos) << line << "\n" << r.err;
        EXPECT_EQ(r.err.find("option"), std::string::npos) << line << "\n" << r.err;
    }
}

TEST(CliOptions, UnknownOptionsAreExitOneNamingTheOption) {
    for (const std::string cmd :
         {"plan a b", "validate a b c", "check a", "solve a", "render a", "export-pddl a",
          "export-ros a", "bench pddl", "bench collision", "bench ik", "bench motion", "bench tamp",
          "bench render", "bench merge a"}) {
        const CliRun r = tamp(cmd + " --frobnicate");
        EXPECT_EQ(r.code, 1) << cmd;
        EXPECT_NE(r.err.find("unknown option '--frobnicate'"), std::string::npos) << cmd << "\n"
                                                                                  << r.err;
        EXPECT_TRUE(r.out.empty()) << cmd << "\n" << r.out;
    }
}

struct BadArgs {
    std::string args;
    std::string message; ///< must appear on stderr
};

TEST(CliOptions, MalformedOptionsAreExitOneNamingTheOption) {
    const std::string plan = "plan " + kHanoiDomain + " " + kHanoi;
    const std::vector<BadArgs> table = {
        {plan + " --timeout", "option '--timeout' expects S"},
        {plan + " --json=yes", "option '--json' takes no value"},
        {plan + " --timeout 1 --timeout 2", "option '--timeout' given twice"},
        {"solve " + kTabletop + " --seed 1 --seed 2", "option '--seed' given twice"},
        {plan + " --planner magic", "magic"},
        {plan + " --memory lots", "--memory expects an integer, got 'lots'"},
        {plan + " extra.pddl", "too many arguments"},
        {"plan " + kHanoi, "missing arguments"},
        {"solve " + kTabletop + " --seed 1.5", "--seed expects an integer, got '1.5'"},
        {"solve " + kTabletop + " --seed ''", "--seed expects an integer"},
        {"export-pddl " + kTabletop + " --out /tmp/x --iteration two", "--iteration"},
        {"render " + kTabletop + " --out /tmp/x.png --samples 2x", "--samples"},
        {"render " + kTabletop + " --out /tmp/x.png --record r.json --time soon", "--time"},
        {"bench ik --targets 1e3", "--targets expects an integer, got '1e3'"},
        {"bench collision --iterations ten", "--iterations"},
        {"bench collision --iterations 99", "--iterations expects at least 100"},
        {"bench motion --resolution nan", "--resolution expects a finite number, got 'nan'"},
        {"bench render --frames 0x10", "--frames"},
        {"bench tamp --seeds -", "--seeds"},
        {"bench nothing", "unknown benchmark 'nothing'"},
        {"bench", "missing arguments"},
    };
    for (const auto& t : table) {
        const CliRun r = tamp(t.args);
        EXPECT_EQ(r.code, 1) << t.args << "\n" << r.err << r.out;
        EXPECT_NE(r.err.find(t.message), std::string::npos) << t.args << "\n" << r.err;
    }
}

TEST(CliOptions, TimeLimitsRejectNonFiniteNegativeAndSloppyNumbers) {
    const std::vector<std::string> commands = {
        "plan " + kHanoiDomain + " " + kHanoi + " --timeout",
        "solve " + kTabletop + " --quiet --timeout",
        "export-pddl " + kTabletop + " --out /tmp/ts-cli-never --timeout",
        "bench pddl --timeout",
        "bench tamp --timeout",
        "bench motion --time-limit",
    };
    for (const auto& cmd : commands)
        for (const char* bad : {"nan", "inf", "-infinity", "-5", "1e999", "0x10", "' 5'", "5s"}) {
            const CliRun r = tamp(cmd + " " + bad);
            EXPECT_EQ(r.code, 1) << cmd << " " << bad << "\n" << r.err;
            const std::string option = cmd.substr(cmd.rfind("--"));
            EXPECT_NE(r.err.find(option), std::string::npos) << cmd << " " << bad << "\n" << r.err;
        }
}

TEST(CliOptions, PlanOptionsKeepTheirMeaning) {
    const std::string plan = "plan " + kHanoiDomain + " " + kHanoi;
    struct Row {
        std::string options;
        const char* planner;
        const char* heuristic;
        bool optimal;
    };
    for (const Row& row : std::vector<Row>{
             {"", "ff", "lmcut", false},
             {"--planner astar --heuristic hmax", "astar", "hmax", false},
             {"--planner=astar --heuristic=blind", "astar", "blind", false},
             {"--optimal", "auto", "lmcut", true},
             {"--optimal --planner astar --timeout 60 --memory 512", "astar", "lmcut", true},
             {"--timeout=60 --planner lama", "lama", "lmcut", false},
         }) {
        const CliRun r = tamp(plan + " " + row.options + " --json");
        ASSERT_EQ(r.code, 0) << row.options << "\n" << r.err;
        auto j = ts::core::parseJson(r.out);
        ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
        EXPECT_EQ(j->value("planner", ""), row.planner) << row.options;
        EXPECT_EQ(j->value("heuristic", ""), row.heuristic) << row.options;
        EXPECT_EQ(j->value("optimal_requested", !row.optimal), row.optimal) << row.options;
        EXPECT_EQ(j->value("status", ""), "solved") << row.options;
        if (row.optimal) {
            EXPECT_EQ(j->value("proved_optimal", false), true) << row.options;
        }
        if (row.optimal) {
            EXPECT_EQ(j->value("cost", 0), 7) << row.options;
        } else {
            EXPECT_GE(j->value("cost", 0), 7) << row.options;
        }
    }
    // --out writes the plan file instead of standard output; `--` ends the options.
    const fs::path out = fs::temp_directory_path() / "ts_cli_options_hanoi.plan";
    fs::remove(out);
    CliRun r =
        tamp("plan --planner astar --out " + out.string() + " -- " + kHanoiDomain + " " + kHanoi);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.find("(move"), std::string::npos) << r.out;
    auto text = ts::core::readTextFile(out.string());
    ASSERT_TRUE(text);
    EXPECT_NE(text->find("(move d1 "), std::string::npos) << *text;
    r = tamp("validate " + kHanoiDomain + " " + kHanoi + " " + out.string() + " --json");
    ASSERT_EQ(r.code, 0) << r.err;
    auto v = ts::core::parseJson(r.out);
    ASSERT_TRUE(v) << r.out;
    for (const char* key :
         {"valid", "steps", "steps_applied", "cost", "unit_cost", "goal_satisfied", "summary"})
        EXPECT_TRUE(v->contains(key)) << key << "\n" << r.out;
    EXPECT_EQ(v->value("valid", false), true);
    EXPECT_EQ(v->value("steps", 0), 7);
    fs::remove(out);
}

TEST(CliOptions, ExportPddlOptionsKeepTheirMeaning) {
    const fs::path dir = fs::temp_directory_path() / "ts_cli_options_export";
    fs::remove_all(dir);
    const CliRun r = tamp("export-pddl " + kTabletop + " --seed 3 --iteration 1 --timeout 60" +
                          " --goal '(attached_to cube1 table-2)' --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(iteration 1)"), std::string::npos) << r.out;
    auto problem = ts::core::readTextFile((dir / "problem.pddl").string());
    ASSERT_TRUE(problem);
    EXPECT_NE(problem->find("(attached_to cube1 table-2)"), std::string::npos) << *problem;
    EXPECT_TRUE(fs::exists(dir / "domain.pddl"));
    fs::remove_all(dir);
}

/// Every key of `keys` is present in `j` (a JSON object).
void expectKeys(const ts::core::Json& j, std::initializer_list<const char*> keys,
                const std::string& what) {
    ASSERT_TRUE(j.is_object()) << what << ": " << j.dump();
    for (const char* k : keys)
        EXPECT_TRUE(j.contains(k)) << what << ": no key " << k << " in " << j.dump();
}

TEST(CliOptions, BenchJsonOutputsParseAndHaveTheDocumentedKeys) {
    {
        const CliRun r = tamp("bench collision --iterations 100 --json");
        ASSERT_EQ(r.code, 0) << r.err;
        auto j = ts::core::parseJson(r.out);
        ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
        expectKeys(*j,
                   {"bench", "world", "scene_objects", "robot_objects", "queries",
                    "in_collision_robot_median_us", "in_collision_full_median_us",
                    "distance_link_median_us", "pose_update_robot_median_us", "grid_map_median_ms",
                    "grid_cells", "colliding_fraction"},
                   "bench collision");
        EXPECT_EQ(j->value("bench", ""), "collision");
    }
    {
        const CliRun r = tamp("bench ik --targets 3 --wb-targets 1 --seed 2 --json");
        ASSERT_EQ(r.code, 0) << r.err;
        auto j = ts::core::parseJson(r.out);
        ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
        expectKeys(*j, {"fk_us", "arm_torso", "whole_body"}, "bench ik");
        expectKeys((*j)["arm_torso"],
                   {"targets", "success", "mean_ms", "median_ms", "p95_ms", "max_ms"},
                   "bench ik arm_torso");
        expectKeys((*j)["whole_body"],
                   {"targets", "feasible", "success_of_feasible", "median_ms", "p95_ms", "mean_ms",
                    "median_ms_all_targets"},
                   "bench ik whole_body");
        EXPECT_EQ((*j)["arm_torso"].value("targets", 0), 3);
        EXPECT_EQ((*j)["whole_body"].value("targets", 0), 1);
    }
    {
        const CliRun r = tamp("bench motion --queries 1 --base-queries 1 --time-limit 0.5 "
                              "--smoothing none --seed 4 --json");
        ASSERT_EQ(r.code, 0) << r.err;
        auto j = ts::core::parseJson(r.out);
        ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
        expectKeys(*j, {"world", "seed", "arm", "base"}, "bench motion");
        expectKeys((*j)["arm"],
                   {"planner", "queries", "solved", "solved_pct", "time_limit_s", "setup_s",
                    "ik_attempts", "total_ms", "total_cpu_ms", "validity_checks", "planning_ms",
                    "smoothing_ms", "timing_ms", "raw_length_rad", "smoothed_length_rad",
                    "duration_s"},
                   "bench motion arm");
        expectKeys((*j)["arm"]["total_ms"], {"median", "p90", "max", "mean"}, "stats");
        expectKeys((*j)["base"],
                   {"grid", "resolution", "queries", "astar_solved", "astar_ms", "dijkstra_ms",
                    "lattice_solved", "lattice_first_ms", "lattice_total_ms",
                    "lattice_final_epsilon"},
                   "bench motion base");
        EXPECT_EQ(j->value("seed", 0), 4);
        EXPECT_EQ((*j)["arm"].value("time_limit_s", 0.0), 0.5);
    }
}

TEST(CliOptions, BenchPddlJsonHasTheDocumentedKeys) {
    // A one-problem suite: SUITE/hanoi/{domain,hanoi-3}.pddl.
    const fs::path suite = fs::temp_directory_path() / "ts_cli_options_suite";
    fs::remove_all(suite);
    fs::create_directories(suite / "hanoi");
    fs::copy_file(kHanoiDomain, suite / "hanoi" / "domain.pddl");
    fs::copy_file(kHanoi, suite / "hanoi" / "hanoi-3.pddl");
    const CliRun r = tamp("bench pddl --suite " + suite.string() +
                          " --timeout 20 --memory 256 --planner astar --domain hanoi --json");
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = ts::core::parseJson(r.out);
    ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
    expectKeys(*j,
               {"suite", "timeout", "results", "summary", "hff_evals_per_second",
                "blind_expansions_per_second", "blind_problem", "blind_expanded",
                "lmcut_evals_per_second", "lmcut_evaluated"},
               "bench pddl");
    EXPECT_EQ(j->value("timeout", 0.0), 20.0);
    ASSERT_EQ((*j)["results"].size(), 1u) << r.out;
    const auto& result = (*j)["results"][0];
    expectKeys(result,
               {"domain", "problem", "planner", "status", "solved", "cost", "length", "expanded",
                "evaluated", "seconds", "ground_seconds", "cpu_seconds", "engine"},
               "bench pddl result");
    EXPECT_EQ(result.value("planner", ""), "astar");
    EXPECT_EQ(result.value("problem", ""), "hanoi-3.pddl");
    EXPECT_EQ(result.value("cost", 0), 7);
    ASSERT_EQ((*j)["summary"].size(), 1u) << r.out;
    expectKeys((*j)["summary"][0],
               {"planner", "domain", "solved", "total", "median_seconds", "ref_ff_solved",
                "solved_of_ff", "ref_ff_median", "ref_lama_solved", "ref_lama_median",
                "ref_astar_solved"},
               "bench pddl summary");
    fs::remove_all(suite);
}

TEST(CliOptions, BenchTampJsonHasTheDocumentedKeys) {
    // A world whose goal is refused at once (the box is larger than the stool).
    const std::string world = source("tests/cli/data/too_small.xml");
    const CliRun r = tamp("bench tamp --world " + world + " --seeds 2 --timeout 30 --json");
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = ts::core::parseJson(r.out);
    ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
    expectKeys(*j, {"benchmark", "seeds", "worlds"}, "bench tamp");
    EXPECT_EQ(j->value("seeds", 0), 2);
    ASSERT_EQ((*j)["worlds"].size(), 1u);
    const auto& w = (*j)["worlds"][0];
    expectKeys(w,
               {"world", "runs", "solved", "successRate", "computeMedian", "computeP10",
                "computeP90", "computeMax", "solverMedian", "iterationsMedian", "executionMedian",
                "executionP90", "baseTravelMedian", "baseTravelP90", "durationOverBoundMedian",
                "failures"},
               "bench tamp world");
    EXPECT_EQ(w.value("runs", 0), 2);
    EXPECT_EQ(w.value("solved", -1), 0);
    EXPECT_EQ(w["failures"].size(), 2u);
}

} // namespace
