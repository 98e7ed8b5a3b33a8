// SPDX-License-Identifier: Apache-2.0
#include "engine_exec.h"

#include <csignal>
#include <cstdlib>

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cli.h"

namespace ts::cli {
namespace {

namespace fs = std::filesystem;

fs::path selfDir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

bool executable(const fs::path& p) {
    return !p.empty() && ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p);
}

} // namespace

bool runsInEngine(const std::vector<std::string>& args) {
    if (args.empty()) return false;
    const std::string& first = args[0];
    if (first == "check" || first == "solve" || first == "render" || first == "export-pddl" ||
        first == "export-ros")
        return true;
    if (first == "bench") return args.size() < 2 || args[1] != "pddl";
    return false;
}

std::string enginePath() {
    const fs::path dir = selfDir();
    if (dir.empty()) return {};
    for (const fs::path& p :
         {dir / "tamp-engine", dir.parent_path() / TS_LIBEXEC_SUBDIR / "tamp-engine"})
        if (executable(p)) return p.lexically_normal().string();
    return {};
}

std::string frontEndPath() {
    const fs::path dir = selfDir();
    if (dir.empty()) return {};
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && self.filename() == "tamp") return self.string();
    // From ${prefix}/${libexecdir}/tamp-studio back up to ${prefix}/bin.
    fs::path prefix = dir;
    for (const auto& part : fs::path(TS_LIBEXEC_SUBDIR))
        if (!part.empty()) prefix = prefix.parent_path();
    for (const fs::path& p : {dir / "tamp", prefix / "bin" / "tamp"})
        if (executable(p)) return p.lexically_normal().string();
    return {};
}

int execEngine(char** argv) {
    const std::string path = enginePath();
    if (path.empty()) {
        std::fprintf(stderr,
                     "tamp: internal error: tamp-engine, which runs this command, is not "
                     "installed next to tamp or in ../%s (reinstall tamp-studio)\n",
                     TS_LIBEXEC_SUBDIR);
        return kExitInternal;
    }
    std::fflush(stdout);
    // SIGINT/SIGTERM stay blocked across exec: the engine's dynamic loader relocates LLVM,
    // OMPL, assimp... for a good part of its start-up, a window in which no handler can exist
    // and a signal would kill it. Blocked, the signal waits; the engine's first handler
    // installation (installInterruptHandlers, from .preinit_array) unblocks it and it becomes
    // a cancel (exit 4). The environment variable says the block is ours to lift.
    sigset_t interrupts, previous;
    sigemptyset(&interrupts);
    sigaddset(&interrupts, SIGINT);
    sigaddset(&interrupts, SIGTERM);
    ::sigprocmask(SIG_BLOCK, &interrupts, &previous);
    ::setenv(kInterruptsBlockedEnv, "1", 1);
    ::execv(path.c_str(), argv);
    ::unsetenv(kInterruptsBlockedEnv);
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    std::fprintf(stderr, "tamp: internal error: cannot run %s: %s\n", path.c_str(),
                 std::strerror(errno));
    return kExitInternal;
}

} // namespace ts::cli
