// SPDX-License-Identifier: Apache-2.0
#include "cli.h"

int main(int argc, char** argv) {
    ts::cli::installInterruptHandlers();
    return ts::cli::runCli(argc, argv);
}
