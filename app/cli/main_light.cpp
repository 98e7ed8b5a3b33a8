// SPDX-License-Identifier: Apache-2.0
// The light `tamp` front end: PDDL commands here, the rest in tamp-engine (CMakeLists.txt).
#include <csignal>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli.h"
#include "engine_exec.h"

namespace {

// SIGINT/SIGTERM wait, blocked, from right after the dynamic loader until a handler exists:
// installInterruptHandlers() (the PDDL commands here, or tamp-engine after the exec) installs
// its handler and then lifts the block, so a signal at any moment of the start-up ends the
// run as cancelled (exit 4) instead of killing it.
void blockInterruptsUntilHandled(int, char**, char**) {
    sigset_t interrupts;
    sigemptyset(&interrupts);
    sigaddset(&interrupts, SIGINT);
    sigaddset(&interrupts, SIGTERM);
    ::sigprocmask(SIG_BLOCK, &interrupts, nullptr);
    ::setenv(ts::cli::kInterruptsBlockedEnv, "1", 1);
}

[[maybe_unused]] __attribute__((section(".preinit_array"),
                                used)) void (*kPreinit)(int, char**,
                                                        char**) = blockInterruptsUntilHandled;

} // namespace

int main(int argc, char** argv) {
    if (ts::cli::runsInEngine(std::vector<std::string>(argv + 1, argv + argc)))
        return ts::cli::execEngine(argv);
    return ts::cli::runCli(argc, argv);
}
