// SPDX-License-Identifier: Apache-2.0
// The exit-code contract of the `tamp` CLI (documented in `tamp --help` and the README).
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "../support/tamp_cli.h"
#include "core/version.h"

namespace {

using ts::test::CliRun;

CliRun tamp(const std::string& args) {
    return ts::test::runTamp(TS_TAMP_EXE, args);
}

int lineCount(const std::string& s) {
    int n = 0;
    for (char c : s)
        n += c == '\n';
    return n;
}

TEST(Cli, VersionMatchesProject) {
    const CliRun r = tamp("--version");
    EXPECT_EQ(r.code, 0);
    EXPECT_EQ(r.out, std::string("tamp ") + ts::core::kVersion + "\n");
}

TEST(Cli, HelpListsCommandsAndExitCodes) {
    const CliRun r = tamp("--help");
    EXPECT_EQ(r.code, 0);
    for (const char* word :
         {"plan", "validate", "check", "solve", "render", "export-pddl", "export-ros", "bench",
          "70  internal error", "2   the problem was proved"})
        EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

TEST(Cli, EverySubcommandHasHelp) {
    for (const char* cmd :
         {"plan", "validate", "check", "solve", "render", "export-pddl", "export-ros", "bench"}) {
        const CliRun r = tamp(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_NE(r.out.find(std::string("Usage: tamp ") + cmd), std::string::npos) << cmd;
    }
    for (const char* b : {"pddl", "collision", "ik", "motion", "tamp", "render", "merge"}) {
        const CliRun r = tamp(std::string("bench ") + b + " --help");
        EXPECT_EQ(r.code, 0) << b;
        EXPECT_NE(r.out.find("--json"), std::string::npos) << b;
    }
}

TEST(Cli, NoArgumentsIsBadInput) {
    EXPECT_EQ(tamp("").code, 1);
}

TEST(Cli, UnknownCommandIsOneLineBadInput) {
    const CliRun r = tamp("frobnicate");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lineCount(r.out), 1);
    EXPECT_NE(r.out.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST(Cli, UnknownOptionIsBadInput) {
    const CliRun r = tamp("check --frobnicate x.xml");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("unknown option '--frobnicate'"), std::string::npos);
}

TEST(Cli, MissingArgumentsIsBadInput) {
    const CliRun r = tamp("plan only-one.pddl");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lineCount(r.out), 1);
    EXPECT_NE(r.out.find("missing arguments"), std::string::npos);
}

TEST(Cli, UnknownBenchmarkIsBadInput) {
    const CliRun r = tamp("bench nothing");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.out.find("unknown benchmark 'nothing'"), std::string::npos);
}

TEST(Cli, MissingFilesAreOneLineBadInputNamingTheFile) {
    const std::string missing = "/nonexistent/dir/missing-file.xml";
    for (const std::string& args : std::vector<std::string>{
             "check " + missing, "plan " + missing + " " + missing,
             "validate " + missing + " " + missing + " " + missing, "solve " + missing}) {
        const CliRun r = tamp(args);
        EXPECT_EQ(r.code, 1) << args << "\n" << r.out;
        EXPECT_EQ(lineCount(r.out), 1) << args << "\n" << r.out;
        EXPECT_NE(r.out.find("missing-file.xml"), std::string::npos) << args << "\n" << r.out;
    }
}

TEST(Cli, SolveOfAnUnreachableGoalExitsTwoWithAReason) {
    // A 0.3 m box cannot rest on a 0.2 m stool-sized table: the loop says so at once.
    const std::string world = std::string(TS_SOURCE_DIR) + "/tests/cli/data/too_small.xml";
    const CliRun r = tamp("solve " + world + " --quiet --timeout 30");
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find("too small for crate"), std::string::npos) << r.out;
}

TEST(Cli, ExportPddlOfAPinnedGoalHasThePinnedPositionAndParses) {
    const auto dir = std::filesystem::temp_directory_path() / "ts_cli_pinned";
    std::filesystem::remove_all(dir);
    const std::string world = std::string(TS_SOURCE_DIR) + "/worlds/tabletop-pinned.xml";
    CliRun r = tamp("export-pddl " + world + " --out " + dir.string());
    ASSERT_EQ(r.code, 0) << r.out;
    std::ifstream in(dir / "problem.pddl");
    const std::string problem((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(problem.find("pinned_cube1_pos"), std::string::npos) << problem;
    EXPECT_NE(problem.find("(free_pos table-2 pinned_cube1_pos)"), std::string::npos) << problem;
    EXPECT_NE(problem.find("(obj_at cube1 pinned_cube1_pos)"), std::string::npos) << problem;
    // Our own parser and planner read it back and find a plan that places cube1 at the pin.
    r = tamp("plan " + (dir / "domain.pddl").string() + " " + (dir / "problem.pddl").string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("(place cube1 table-2 robot pinned_cube1_pos"), std::string::npos)
        << r.out;
    std::filesystem::remove_all(dir);
}

TEST(Cli, SolveOfAPinInsideAnObjectIsBadInputWithTheLine) {
    const auto dir = std::filesystem::temp_directory_path() / "ts_cli_bad_pin";
    std::filesystem::create_directories(dir);
    const auto world = dir / "bad_pin.xml";
    std::ofstream(world) << R"(<?xml version="1.0"?>
<world version="1" name="bad_pin">
  <table name="table-1">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1" y="0" z="0"/>
  </table>
  <object>
    <name name="lamp"/>
    <size x="0.1" y="0.1" z="0.3"/>
    <position x="0.2" y="0" z="0.15"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="false"/>
  </object>
  <object>
    <name name="cube1"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.2" y="0" z="0.025"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <goal x="0.2" y="0.02">(attached_to cube1 table-1)</goal>
</world>
)";
    const CliRun r = tamp("solve " + world.string() + " --quiet --timeout 30");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("bad_pin.xml:23"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("inside lamp"), std::string::npos) << r.out;
    std::filesystem::remove_all(dir);
}

// Issue 16 section 2: the light `tamp` links the PDDL library only; the geometric commands
// run in tamp-engine. `ldd` lists every shared library the executable maps at start.
TEST(Cli, FrontEndLoadsNoGeometryOrGlLibraries) {
    FILE* pipe = ::popen(("ldd " + std::string(TS_TAMP_EXE) + " 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string libs;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe))
        libs += buf.data();
    ASSERT_EQ(::pclose(pipe), 0) << libs;
    ASSERT_NE(libs.find("libc.so"), std::string::npos) << libs;
    for (const char* heavy : {"OSMesa", "LLVM", "libompl", "assimp", "Bullet", "boost", "Qt6",
                              "libGL", "urdfdom", "nlopt"})
        EXPECT_EQ(libs.find(heavy), std::string::npos) << heavy << " in\n" << libs;
}

// The front end's command list (commands_light.cpp) is the engine's.
TEST(Cli, FrontEndHelpIsTheEngineHelp) {
    const CliRun light = tamp("--help");
    FILE* pipe = ::popen((std::string(TS_ENGINE_EXE) + " --help 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string engine;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe))
        engine += buf.data();
    EXPECT_EQ(::pclose(pipe), 0);
    EXPECT_EQ(light.code, 0);
    EXPECT_EQ(light.out, engine);
}

TEST(Cli, BenchListIsAnsweredByTheEngine) {
    const CliRun r = tamp("bench --help");
    EXPECT_EQ(r.code, 0);
    for (const char* b :
         {"  pddl ", "  collision ", "  ik ", "  motion ", "  tamp ", "  render ", "  merge "})
        EXPECT_NE(r.out.find(b), std::string::npos) << b << "\n" << r.out;
}

} // namespace

namespace {
std::string tabletop() {
    return std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml";
}

std::filesystem::path writeWorld(const std::string& name, const std::string& xml) {
    const auto dir = std::filesystem::temp_directory_path() / ("ts_cli_" + name);
    std::filesystem::create_directories(dir);
    const auto path = dir / (name + ".xml");
    std::ofstream(path) << xml;
    return path;
}
} // namespace

// Issue 19 item 7: a negated goal is refused at once as bad input, not run to exit 70.
TEST(Cli, ANegatedGoalIsBadInputAtOnce) {
    const CliRun r =
        tamp("solve " + tabletop() + " --quiet --goal \"(not (attached_to cylinder1 table-1))\"");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("negated goals are not supported"), std::string::npos) << r.out;
}

// Issue 15: a goal naming a missing entity is an error of `tamp check`, with file:line.
TEST(Cli, CheckRefusesAGoalNamingAMissingEntityWithTheLine) {
    const auto world = writeWorld("ghost", R"(<world version="1">
  <table name="t"><size width="1" depth="1" height="0.7"/></table>
  <goal>(attached_to ghost t)</goal>
</world>
)");
    const CliRun r = tamp("check " + world.string());
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("ghost.xml:3"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("'ghost' is not an entity"), std::string::npos) << r.out;
    std::filesystem::remove_all(world.parent_path());
}

// Issue 15: names that collide as PDDL symbols; check says how each goal is planned.
// Derived predicates end to end (issue 16): every planner plans them, the validator evaluates
// them (a plan that never makes g reachable fails at its step, one that opens the trap road
// misses the derived (safe) goal), and rules that are not stratifiable are bad input with the
// file and line.
TEST(Cli, DerivedPredicatesArePlannedAndValidated) {
    const std::string data = std::string(TS_SOURCE_DIR) + "/tests/cli/data/";
    const std::string domain = data + "derived-roads-domain.pddl";
    const std::string problem = data + "derived-roads-problem.pddl";
    const auto dir =
        std::filesystem::temp_directory_path() / ("ts_cli_derived_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (const char* planner : {"ff", "lama", "astar", "auto --optimal"}) {
        const std::string plan = (dir / "plan.txt").string();
        const CliRun r =
            tamp("plan " + domain + " " + problem + " --planner " + planner + " --out " + plan);
        ASSERT_EQ(r.code, 0) << planner << ": " << r.out;
        EXPECT_NE(r.out.find("plan valid, cost 4"), std::string::npos) << planner << ": " << r.out;
        const CliRun v = tamp("validate " + domain + " " + problem + " " + plan);
        EXPECT_EQ(v.code, 0) << planner << ": " << v.out;
    }
    auto write = [&](const std::string& name, const std::string& text) {
        std::ofstream((dir / name).string()) << text;
        return (dir / name).string();
    };
    const CliRun unreached = tamp("validate " + domain + " " + problem + " " +
                                  write("bad.txt", "(open-road home a)\n(open-road a b)\n"
                                                   "(celebrate g)\n"));
    EXPECT_EQ(unreached.code, 1);
    EXPECT_NE(unreached.out.find("bad.txt:3: error: step 3 (celebrate g): unsatisfied "
                                 "precondition: (reachable g) is false"),
              std::string::npos)
        << unreached.out;
    const CliRun unsafe =
        tamp("validate " + domain + " " + problem + " " +
             write("trap.txt", "(open-road home a)\n(open-road a b)\n(open-road b g)\n"
                               "(open-road home trap)\n(celebrate g)\n"));
    EXPECT_EQ(unsafe.code, 1);
    EXPECT_NE(unsafe.out.find("goal not satisfied: (safe) is false"), std::string::npos)
        << unsafe.out;
    std::ifstream in(domain);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string rule = "(:derived (cut-off ?p) (not (reachable ?p)))";
    ASSERT_NE(text.find(rule), std::string::npos);
    text.replace(text.find(rule), rule.size(),
                 rule + "\n  (:derived (reachable ?p) (not (cut-off ?p)))");
    const CliRun cyclic = tamp("plan " + write("cyclic.pddl", text) + " " + problem);
    EXPECT_EQ(cyclic.code, 1);
    EXPECT_NE(cyclic.out.find("cyclic.pddl:14:3: error: derived predicate 'cut-off' depends "
                              "negatively on itself"),
              std::string::npos)
        << cyclic.out;
    std::filesystem::remove_all(dir);
}

TEST(Cli, CheckShowsHowAGoalIsPlanned) {
    auto text = [] {
        std::ifstream in(tabletop());
        return std::string((std::istreambuf_iterator<char>(in)), {});
    }();
    for (auto [from, to] :
         {std::pair{"\"cube1\"", "\"cylinder\""}, std::pair{"\"cylinder1\"", "\"Cylinder\""},
          std::pair{"(attached_to cylinder1 ", "(attached_to Cylinder "}})
        text.replace(text.find(from), std::string(from).size(), to);
    const auto world = writeWorld("renamed", text);
    const CliRun r = tamp("check " + world.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("(attached_to Cylinder table-2)  planned as (attached_to cylinder_2 "
                         "table-2)"),
              std::string::npos)
        << r.out;
    std::filesystem::remove_all(world.parent_path());
}

// Issue 19 item 8: a run that stops at a sampling or iteration limit proved nothing: exit 3,
// the limit and the option to raise it; bad limits are bad input.
TEST(Cli, GivingUpExitsThreeNamingTheLimitAndTheOption) {
    std::string walls;
    for (
        const char* w :
        {R"(<object><name name="wall_w"/><size x="0.02" y="0.2" z="0.12"/><position x="-0.23" y="0.12" z="0.06"/>)",
         R"(<object><name name="wall_e"/><size x="0.02" y="0.2" z="0.12"/><position x="-0.07" y="0.12" z="0.06"/>)",
         R"(<object><name name="wall_n"/><size x="0.14" y="0.02" z="0.12"/><position x="-0.15" y="0.21" z="0.06"/>)",
         R"(<object><name name="wall_s"/><size x="0.14" y="0.02" z="0.12"/><position x="-0.15" y="0.03" z="0.06"/>)"})
        walls +=
            std::string(w) +
            R"(<reference ref="table-1"/><shape shape="box"/><graspable graspable="false"/></object>
)";
    const auto world = writeWorld("boxed", R"(<world version="1">
<planner seed="1" top_grasp="false" max_iterations="50"/>
<table name="table-1"><size width="0.8" depth="0.6" height="0.72"/><position x="1"/></table>
<table name="table-2"><size width="0.8" depth="0.6" height="0.72"/><position x="0" y="1.5"/><orientation yaw="1.5707963"/></table>
<object><name name="cube1"/><size x="0.05" y="0.05" z="0.05"/><position x="-0.15" y="0.12" z="0.025"/><reference ref="table-1"/><shape shape="box"/><graspable graspable="true"/></object>
)" + walls + R"(<goal>(attached_to cube1 table-2)</goal>
</world>
)");
    CliRun r = tamp("solve " + world.string() + " --quiet --max-iterations 2 --timeout 200");
    EXPECT_EQ(r.code, 3) << r.out;
    EXPECT_NE(r.out.find("gave-up: gave up"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("raise it with --max-"), std::string::npos) << r.out;
    r = tamp("solve " + world.string() + " --quiet --max-base-poses 0");
    EXPECT_EQ(r.code, 1) << r.out;
    std::filesystem::remove_all(world.parent_path());
}
