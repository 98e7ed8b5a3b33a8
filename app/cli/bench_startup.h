// SPDX-License-Identifier: Apache-2.0
#pragma once

// The start-up figure of `tamp bench pddl` (issue 16 section 2): the light `tamp` and
// tamp-engine spawned repeatedly on --version and on a tiny plan / validate, each run's wall
// time, CPU time and peak resident memory (wait4's rusage), medians and maxima over the runs.

#include <string>
#include <vector>

#include "core/json.h"

namespace ts::cli {

struct StartupCase {
    std::string name; ///< "tamp --version", "tamp plan", ...
    std::string exe;  ///< the executable spawned
    int runs = 0;     ///< successful runs (exit 0)
    double medianMs = -1;
    double maxMs = -1;
    double medianCpuMs = -1; ///< user + system time: what the run costs on an idle machine
    double medianRssMB = -1;
    double maxRssMB = -1;
};

/// Spawns each case `runs` times (output discarded). The tiny problem is written to a
/// temporary folder. Cases whose executable is missing are left out.
[[nodiscard]] std::vector<StartupCase> measureStartup(int runs);

/// The figures as a JSON array.
[[nodiscard]] core::Json startupJson(const std::vector<StartupCase>& cases);

} // namespace ts::cli
