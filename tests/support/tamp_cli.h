// SPDX-License-Identifier: Apache-2.0
#pragma once

// Running the `tamp` binary from a test (TS_TAMP_EXE, set by the test's CMake target), and
// what a test may compare between two runs of one seed.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ts::test {

struct CliRun {
    int code = -1;
    std::string out; ///< stdout and stderr together
};

/// `exe args 2>&1` through the shell; code is the exit status (-1 when killed by a signal).
inline CliRun runTamp(const std::string& exe, const std::string& args) {
    const std::string cmd = exe + " " + args + " 2>&1";
    CliRun r;
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (std::fgets(buf.data(), buf.size(), pipe))
        r.out += buf.data();
    const int status = ::pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

// Sanitizer builds run IK and RRT several times slower, so a CPU-time cap may end one run's
// search and not another's: there the motion of two runs of one seed may differ, and tests
// compare only the task-level outcome.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kMotionReproducible = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kMotionReproducible = false;
#else
inline constexpr bool kMotionReproducible = true;
#endif
#else
inline constexpr bool kMotionReproducible = true;
#endif

} // namespace ts::test
