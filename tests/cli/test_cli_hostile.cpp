// SPDX-License-Identifier: Apache-2.0
// The CLI against hostile input (issue 19): special files as inputs and outputs, lost
// standard output, limits that are not numbers, early signals, misleading messages. A hang
// fails through the test's ctest TIMEOUT, never through a timed assertion.
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/json.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1;
    std::string out; // stdout and stderr together, or stderr alone with a redirect in args
};

/// Runs `tamp ARGS` through the shell; `redirect` replaces the default "2>&1".
CliRun tamp(const std::string& args, const std::string& redirect = "2>&1") {
    const std::string cmd = std::string(TS_TAMP_EXE) + " " + args + " " + redirect;
    CliRun r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
        r.out.append(buf.data(), n);
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

bool has(const CliRun& r, const std::string& text) {
    return r.out.find(text) != std::string::npos;
}

std::string source(const std::string& rel) {
    return std::string(TS_SOURCE_DIR) + "/" + rel;
}
std::string pddlData(const std::string& name) {
    return source("tests/pddl/data/" + name);
}
const std::string kHanoi = pddlData("hanoi-domain.pddl") + " " + pddlData("hanoi-3.pddl");

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name)
        : path(fs::temp_directory_path() / ("ts-cli-" + name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path p = path / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
};

/// A world with two tables, a cube on table-1 and `extra` elements.
std::string world(const std::string& extra, const std::string& robot = "x=\"0\" y=\"0\"") {
    return "<world version=\"1\">\n"
           "  <robot " +
           robot +
           " yaw=\"0\"/>\n"
           "  <table name=\"table-1\"><size width=\"0.8\" depth=\"0.6\" height=\"0.72\"/>"
           "<position x=\"1\" y=\"0\" z=\"0\"/></table>\n"
           "  <table name=\"table-2\"><size width=\"0.8\" depth=\"0.6\" height=\"0.72\"/>"
           "<position x=\"0\" y=\"1.5\" z=\"0\"/></table>\n"
           "  <object><name name=\"cube1\"/><size x=\"0.05\" y=\"0.05\" z=\"0.05\"/>"
           "<position x=\"0\" y=\"0\" z=\"0.025\"/><reference ref=\"table-1\"/>"
           "<shape shape=\"box\"/><graspable graspable=\"true\"/></object>\n" +
           extra + "</world>\n";
}

// --- special files as inputs (item 2) ---------------------------------------------------------

TEST(HostileCli, CheckOfAFifoEndsAtOnceSayingWhatItIs) {
    const TempDir dir("fifo");
    const std::string fifo = dir.file("world.xml");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Today this blocks in open() forever (the ctest TIMEOUT turns that into a failure).
    const CliRun r = tamp("check " + fifo);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(has(r, "FIFO")) << r.out;
    const CliRun p = tamp("plan " + fifo + " " + pddlData("hanoi-3.pddl"));
    EXPECT_EQ(p.code, 1) << p.out;
    EXPECT_TRUE(has(p, "FIFO")) << p.out;
}

TEST(HostileCli, DevZeroAsWorldDomainProblemOrPlanIsRefusedUnread) {
    const std::string d = pddlData("hanoi-domain.pddl"), p = pddlData("hanoi-3.pddl");
    for (const std::string& args : std::vector<std::string>{
             "check /dev/zero", "plan /dev/zero " + p, "plan " + d + " /dev/zero",
             "validate " + d + " " + p + " /dev/zero", "solve /dev/zero"}) {
        const CliRun r = tamp(args);
        EXPECT_EQ(r.code, 1) << args << "\n" << r.out;
        EXPECT_TRUE(has(r, "character device")) << args << "\n" << r.out;
    }
}

// --- outputs (items 5 and 6) ------------------------------------------------------------------

TEST(HostileCli, LostStandardOutputIsExitOne) {
    for (const std::string& args :
         std::vector<std::string>{"plan " + kHanoi, "plan " + kHanoi + " --json",
                                  "check " + source("worlds/tabletop.xml"), "--help"}) {
        const CliRun r = tamp(args, "2>&1 >/dev/full");
        EXPECT_EQ(r.code, 1) << args << "\n" << r.out;
        EXPECT_TRUE(has(r, "cannot write to standard output")) << args << "\n" << r.out;
    }
    // solve of a goal that already holds: exit 0 with its tables, unless stdout is lost.
    const std::string solve =
        "solve " + source("worlds/tabletop.xml") + " --goal \"(attached_to cube1 table-1)\"";
    ASSERT_EQ(tamp(solve + " --quiet").code, 0);
    const CliRun r = tamp(solve, "2>&1 >/dev/full");
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(has(r, "cannot write to standard output")) << r.out;
}

TEST(HostileCli, OutToACharacterDeviceWritesThroughIt) {
    struct stat before {};
    ASSERT_EQ(::stat("/dev/null", &before), 0);
    const CliRun r = tamp("plan " + kHanoi + " --out /dev/null");
    EXPECT_EQ(r.code, 0) << r.out;
    struct stat after {};
    ASSERT_EQ(::stat("/dev/null", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(after.st_rdev, before.st_rdev);
    EXPECT_EQ(after.st_ino, before.st_ino);
    // --out /dev/stdout: the plan arrives on the pipe.
    const CliRun out = tamp("plan " + kHanoi + " --out /dev/stdout");
    EXPECT_EQ(out.code, 0) << out.out;
    EXPECT_TRUE(has(out, "(move d1 ")) << out.out;
}

// --- limits (item 9, CLI parts) ---------------------------------------------------------------

TEST(HostileCli, TimeoutsThatAreNotFiniteAndNonNegativeAreRefusedEverywhere) {
    const std::string w = source("worlds/tabletop.xml");
    for (const char* bad : {"inf", "nan", "-5", "1e400", "abc", "0x10"}) {
        for (const std::string& cmd :
             std::vector<std::string>{"plan " + kHanoi, "solve " + w + " --quiet"}) {
            const CliRun r = tamp(cmd + " --timeout " + bad);
            EXPECT_EQ(r.code, 1) << cmd << " --timeout " << bad << "\n" << r.out;
            EXPECT_TRUE(has(r, "--timeout")) << cmd << " --timeout " << bad << "\n" << r.out;
        }
    }
}

TEST(HostileCli, AHugeTimeoutMeansNoLimitInsteadOfAnExpiredOne) {
    // 9e18 s overflowed the steady clock: the deadline lay in the past and the planner
    // stopped at once with exit 3.
    for (const char* t : {"9e18", "1e300"}) {
        const CliRun r = tamp("plan " + kHanoi + " --timeout " + t);
        EXPECT_EQ(r.code, 0) << t << "\n" << r.out;
        EXPECT_TRUE(has(r, "; cost = ")) << t << "\n" << r.out;
    }
}

/// True once `pid` catches `signal` (its SigCgt mask in /proc), i.e. its handler is in place.
bool catches(pid_t pid, int signal) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("SigCgt:", 0) == 0)
            return ((std::stoull(line.substr(7), nullptr, 16) >> (signal - 1)) & 1u) != 0;
    return false;
}

/// Starts `tamp ARGS...` (no shell), sends `signal` as soon as the process catches it, and
/// returns the wait status.
int signalledAtOnce(const std::vector<std::string>& args, int signal) {
    std::vector<std::string> argv{TS_TAMP_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv)
        cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const int rc = ::posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) return -1;
    while (!catches(pid, signal)) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) return status; // ended already
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(pid, signal);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

TEST(HostileCli, ASignalAsSoonAsItCanBeCaughtIsExitFour) {
    // A solve that runs for long (the world's 300 s budget). The handler is installed before
    // the libraries' initialisers; a signal that arrives then, long before the loop polls
    // its token, must still end the run as cancelled (exit 4), not be lost or kill it.
    const std::vector<std::string> args{"solve", source("worlds/hampered.xml"), "--quiet"};
    for (int sig : {SIGINT, SIGTERM}) {
        const int status = signalledAtOnce(args, sig);
        ASSERT_NE(status, -1);
        EXPECT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 4) << "signal " << sig;
    }
}

TEST(HostileCli, ASignalDuringStartUpIsACancelNotAKill) {
    // The earliest possible signal: already pending when tamp starts (blocked in the child,
    // raised, then exec). Before any handler exists — the dynamic loader's relocations of the
    // engine's libraries take tens of milliseconds — it must wait, blocked, and become a
    // cancel once the handler is in place: exit 4, neither death nor a run that ignores it.
    for (int sig : {SIGINT, SIGTERM}) {
        const pid_t pid = ::fork();
        ASSERT_NE(pid, -1);
        if (pid == 0) {
            sigset_t set;
            sigemptyset(&set);
            sigaddset(&set, sig);
            ::sigprocmask(SIG_BLOCK, &set, nullptr);
            ::raise(sig); // pending across exec
            const int devnull = ::open("/dev/null", O_WRONLY);
            ::dup2(devnull, 1);
            ::dup2(devnull, 2);
            std::string exe = TS_TAMP_EXE, cmd = "solve", world = source("worlds/hampered.xml"),
                        quiet = "--quiet";
            char* argv[] = {exe.data(), cmd.data(), world.data(), quiet.data(), nullptr};
            ::execv(argv[0], argv);
            ::_exit(127);
        }
        int status = 0;
        while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
        EXPECT_FALSE(WIFSIGNALED(status)) << "killed by signal " << WTERMSIG(status);
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 4) << "signal " << sig;
    }
}

// --- messages (item 10) -----------------------------------------------------------------------

TEST(HostileCli, PlanJsonOnBadInputStillPrintsOneJsonObject) {
    const TempDir dir("json");
    const std::string broken = dir.write("broken.pddl", "(define (domain x)\n  (:action\n");
    for (const std::string& args :
         std::vector<std::string>{"plan " + broken + " " + pddlData("hanoi-3.pddl") + " --json",
                                  "plan /nonexistent/domain.pddl /nonexistent/problem.pddl --json",
                                  "plan " + kHanoi + " --json --timeout nan"}) {
        const CliRun r = tamp(args, "2>/dev/null");
        EXPECT_EQ(r.code, 1) << args;
        auto j = ts::core::parseJson(r.out);
        ASSERT_TRUE(j) << args << "\n" << r.out;
        EXPECT_EQ(j->value("status", ""), "bad-input") << r.out;
        EXPECT_FALSE(j->value("message", "").empty()) << r.out;
        EXPECT_EQ(r.out.back(), '\n');
        EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line: " << r.out;
    }
}

TEST(HostileCli, CheckSaysARobotFarAwayIsOutsideTheMap) {
    const TempDir dir("far");
    const CliRun r = tamp("check " + dir.write("far.xml", world("", "x=\"1e6\" y=\"0\"")));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(has(r, "outside the map")) << r.out;
    EXPECT_FALSE(has(r, "is blocked")) << r.out;
}

TEST(HostileCli, CheckAcceptsALidRestingOnTheWallsOfABox) {
    // An open box of five plates on table-2 (furniture) and a lid item on its walls: the lid
    // touches no support surface, only the walls' tops.
    const std::string plate = "<object><name name=\"%s\"/><size x=\"%s\" y=\"%s\" z=\"%s\"/>"
                              "<position x=\"%s\" y=\"%s\" z=\"%s\"/><shape shape=\"box\"/>"
                              "<kind kind=\"furniture\"/></object>\n";
    auto part = [&](const char* n, const char* sx, const char* sy, const char* sz, const char* x,
                    const char* y, const char* z) {
        char buf[512];
        std::snprintf(buf, sizeof buf, plate.c_str(), n, sx, sy, sz, x, y, z);
        return std::string(buf);
    };
    // Box 0.2 x 0.2 x 0.1 m standing on the floor at (-2, -2): walls 0.01 thick.
    const std::string box = part("floor", "0.2", "0.2", "0.01", "-2", "-2", "0.005") +
                            part("wall_w", "0.01", "0.2", "0.1", "-2.095", "-2", "0.05") +
                            part("wall_e", "0.01", "0.2", "0.1", "-1.905", "-2", "0.05") +
                            part("wall_s", "0.18", "0.01", "0.1", "-2", "-2.095", "0.05") +
                            part("wall_n", "0.18", "0.01", "0.1", "-2", "-1.905", "0.05");
    const std::string lid = "<object><name name=\"lid\"/><size x=\"0.2\" y=\"0.2\" z=\"0.01\"/>"
                            "<position x=\"-2\" y=\"-2\" z=\"0.105\"/><shape shape=\"box\"/>"
                            "<graspable graspable=\"true\"/></object>\n";
    const TempDir dir("lid");
    const CliRun r = tamp("check " + dir.write("lid.xml", world(box + lid)));
    EXPECT_FALSE(has(r, "'lid' floats")) << r.out;
    // A lid 5 cm above the walls does float, and the gap is measured to the walls' tops.
    const std::string high = "<object><name name=\"lid\"/><size x=\"0.2\" y=\"0.2\" z=\"0.01\"/>"
                             "<position x=\"-2\" y=\"-2\" z=\"0.155\"/><shape shape=\"box\"/>"
                             "<graspable graspable=\"true\"/></object>\n";
    const CliRun f = tamp("check " + dir.write("high.xml", world(box + high)));
    EXPECT_EQ(f.code, 1) << f.out;
    EXPECT_TRUE(has(f, "'lid' floats 50.0 mm")) << f.out;
}

TEST(HostileCli, CheckRefusesInvalidUtf8WithFileAndLine) {
    const TempDir dir("utf8");
    const std::string path = dir.write(
        "bad.xml", world("<object><name name=\"caf\xe9\"/><size x=\"0.05\" y=\"0.05\" "
                         "z=\"0.05\"/><position x=\"0.2\" y=\"0\" z=\"0.025\"/>"
                         "<reference ref=\"table-1\"/><shape shape=\"box\"/></object>\n"));
    const CliRun r = tamp("check " + path);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(has(r, path + ":6:")) << r.out;
    EXPECT_TRUE(has(r, "not valid UTF-8")) << r.out;
}

TEST(HostileCli, CheckNormalisesAHugeQuaternionInsteadOfCallingItZero) {
    const TempDir dir("quat");
    const std::string obj = "<object><name name=\"q\"/><size x=\"0.05\" y=\"0.05\" z=\"0.05\"/>"
                            "<position x=\"0.2\" y=\"0\" z=\"0.025\"/>"
                            "<orientation x=\"0\" y=\"0\" z=\"0\" w=\"1e200\"/>"
                            "<reference ref=\"table-1\"/><shape shape=\"box\"/></object>\n";
    const CliRun r = tamp("check " + dir.write("q.xml", world(obj)));
    EXPECT_FALSE(has(r, "zero quaternion")) << r.out;
    EXPECT_TRUE(has(r, "norm 1e+200; normalised")) << r.out;
    EXPECT_EQ(r.code, 0) << r.out;
}

TEST(HostileCli, CheckRefusesAMeshThatReadsOutsideTheWorldFolder) {
    const TempDir dir("gltf");
    // A secret beside the world's folder, and a glTF in the world's folder naming it.
    const float v[9] = {0, 0, 0, 0.1f, 0, 0, 0, 0.1f, 0};
    dir.write("secret.bin", std::string(reinterpret_cast<const char*>(v), sizeof v));
    dir.write("w/m.gltf",
              R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "buffers": [{"uri": "../secret.bin", "byteLength": 36}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [0.1, 0.1, 0]}]})");
    const std::string obj = "<object><name name=\"m\"/><position x=\"-2\" y=\"-2\" z=\"0\"/>"
                            "<shape shape=\"mesh\"/><mesh file=\"m.gltf\"/></object>\n";
    const CliRun r = tamp("check " + dir.write("w/world.xml", world(obj)));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(has(r, "outside the folder tree")) << r.out;
    // A mesh path that is a FIFO: named as such, and no hang.
    ASSERT_EQ(::mkfifo(dir.file("w/pipe.stl").c_str(), 0600), 0);
    const std::string fifo = "<object><name name=\"p\"/><position x=\"-2\" y=\"-2\" z=\"0\"/>"
                             "<shape shape=\"mesh\"/><mesh file=\"pipe.stl\"/></object>\n";
    const CliRun f = tamp("check " + dir.write("w/fifo.xml", world(fifo)));
    EXPECT_EQ(f.code, 1) << f.out;
    EXPECT_TRUE(has(f, "FIFO")) << f.out;
    EXPECT_FALSE(has(f, "no such file")) << f.out;
}

} // namespace
