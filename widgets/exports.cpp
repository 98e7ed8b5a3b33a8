// SPDX-License-Identifier: Apache-2.0
#include "exports.h"

#include <filesystem>
#include <memory>

#include "core/text_file.h"
#include "planning.h"
#include "tamp/loop.h"
#include "tamp/solve_request.h"
#include "tamp/task_planner.h"

namespace ts::widgets {

core::Result<PddlPair> currentStatePddl(const world::WorldDocument& world,
                                        const std::string& problemName) {
    auto domain = tamp::loadTiagoDomain();
    if (!domain) return core::fail(domain.error());
    // The one solve request and the loop's own start state: what Plan would send first.
    auto options = tamp::solveOptions(world);
    if (!options) return core::fail(options.error());
    auto backend = defaultBackendFactory()(world);
    if (!backend) return core::fail(backend.error());
    auto problem = tamp::initialProblem(**backend, *options, problemName);
    if (!problem) return core::fail(problem.error());
    return PddlPair{*domain, std::move(*problem)};
}

core::Result<PddlPair> iterationPddl(const tamp::ExecutionRecord& record, int index) {
    if (index < 0 || index >= int(record.iterations.size()))
        return core::fail(
            core::badInput("no iteration " + std::to_string(index + 1) + " in the record"));
    return PddlPair{record.domainText, record.iterations[std::size_t(index)].problemText};
}

core::Result<std::string> writePddl(const PddlPair& pddl, const std::string& problemPath) {
    const std::filesystem::path p(problemPath);
    const std::string domainPath =
        (p.parent_path() / (p.stem().string() + "-domain.pddl")).string();
    if (auto st = core::writeFileAtomic(domainPath, pddl.domain); !st)
        return core::fail(st.error());
    if (auto st = core::writeFileAtomic(problemPath, pddl.problem); !st)
        return core::fail(st.error());
    return domainPath;
}

core::Status writePlan(const tamp::ExecutionRecord& record, const std::string& path) {
    return core::writeFileAtomic(path, tamp::planText(record.executedPlan));
}

} // namespace ts::widgets
