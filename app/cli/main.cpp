// SPDX-License-Identifier: Apache-2.0
#include "cli.h"

namespace {

// SIGINT/SIGTERM must cancel (exit 4) from the first millisecond, not kill the process. The
// shared libraries' initialisers (assimp, OMPL, Bullet, OSMesa's LLVM, ...) take a good part
// of the start-up time and run before main(): an ELF .preinit_array entry of the executable
// runs before all of them, right after the dynamic loader's relocations.
void installBeforeLibraries(int, char**, char**) {
    ts::cli::installInterruptHandlers();
}

[[maybe_unused]] __attribute__((section(".preinit_array"),
                                used)) void (*kPreinit)(int, char**,
                                                        char**) = installBeforeLibraries;

} // namespace

int main(int argc, char** argv) {
    ts::cli::installInterruptHandlers(); // again, in case the platform has no .preinit_array
    return ts::cli::runCli(argc, argv);
}
