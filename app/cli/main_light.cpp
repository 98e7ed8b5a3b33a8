// SPDX-License-Identifier: Apache-2.0
// The light `tamp` front end: PDDL commands here, the rest in tamp-engine (CMakeLists.txt).
#include <string>
#include <vector>

#include "cli.h"
#include "engine_exec.h"

int main(int argc, char** argv) {
    if (ts::cli::runsInEngine(std::vector<std::string>(argv + 1, argv + argc)))
        return ts::cli::execEngine(argv);
    return ts::cli::runCli(argc, argv);
}
