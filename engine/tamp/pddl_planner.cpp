// SPDX-License-Identifier: Apache-2.0
// The engine/pddl planner behind the TaskPlanner interface: parse the domain once, parse
// and ground each problem, search FF-style (then A* with `optimal`).
#include <map>

#include "core/stopwatch.h"
#include "pddl/grounder.h"
#include "pddl/parser.h"
#include "pddl/search.h"
#include "tamp/task_planner.h"

namespace ts::tamp {
namespace {

class PddlPlanner final : public TaskPlanner {
public:
    PlanOutcome plan(const std::string& domainText, const std::string& problemText,
                     const PlanOptions& options) override {
        core::Stopwatch sw;
        PlanOutcome out;
        out.solver = options.optimal ? "FF+A*" : "FF";
        if (!domain_ || domainText != domainText_) {
            auto d = pddl::parseDomain(domainText, "tiago.pddl");
            if (!d) {
                out.status = PlanStatus::Failed;
                out.error = d.error();
                return out;
            }
            domain_ = std::move(*d);
            domainText_ = domainText;
        }
        auto problem = pddl::parseProblem(problemText, "problem.pddl", *domain_);
        if (!problem) {
            out.status = PlanStatus::Failed;
            out.error = problem.error();
            out.seconds = sw.seconds();
            return out;
        }
        core::Deadline deadline(options.timeoutSeconds, options.cancel);
        // The domain's pick and place name the arm's current position only to delete it:
        // compiling such state-determined parameters away grounds ~80x fewer actions.
        pddl::GroundOptions go;
        go.compileFreeParameters = true;
        auto task = pddl::ground(*domain_, *problem, deadline, go);
        if (!task) {
            out.seconds = sw.seconds();
            switch (task.error().code) {
            case core::ErrorCode::Cancelled: out.status = PlanStatus::Cancelled; break;
            case core::ErrorCode::Limit: out.status = PlanStatus::Timeout; break;
            case core::ErrorCode::Unsolvable: out.status = PlanStatus::NoPlan; break;
            default: out.status = PlanStatus::Failed; out.error = task.error();
            }
            return out;
        }
        out.groundActions = task->actions.size();
        pddl::SearchOptions so;
        so.planner = options.optimal ? pddl::PlannerKind::Auto : pddl::PlannerKind::FF;
        so.optimal = options.optimal;
        so.timeoutSeconds = options.timeoutSeconds > 0
                                ? std::max(0.01, options.timeoutSeconds - sw.seconds())
                                : 0.0;
        so.cancel = options.cancel;
        so.anytime = options.anytime && !options.optimal;
        so.anytimeSeconds = options.anytimeSeconds;
        pddl::SearchResult r = pddl::search(*task, so);
        out.seconds = sw.seconds();
        out.evaluated = r.stats.evaluated;
        out.generated = r.stats.generated;
        out.provedOptimal = r.provedOptimal;
        if (options.optimal && r.stats.engine == "astar") out.solver = "FF+A*";
        if (so.anytime && r.improvements.size() > 1) out.solver = "FF+anytime";
        switch (r.status) {
        case pddl::SearchStatus::Solved: out.status = PlanStatus::Solved; break;
        case pddl::SearchStatus::Unsolvable: out.status = PlanStatus::NoPlan; return out;
        case pddl::SearchStatus::Timeout:
        case pddl::SearchStatus::MemoryLimit: out.status = PlanStatus::Timeout; return out;
        case pddl::SearchStatus::Cancelled: out.status = PlanStatus::Cancelled; return out;
        }
        for (const std::string& step : r.steps) {
            auto call = parseActionCall(step);
            if (!call) {
                out.status = PlanStatus::Failed;
                out.error = call.error();
                return out;
            }
            out.plan.push_back(std::move(*call));
        }
        return out;
    }

private:
    std::optional<pddl::Domain> domain_;
    std::string domainText_;
};

} // namespace

std::unique_ptr<TaskPlanner> makePddlPlanner() {
    return std::make_unique<PddlPlanner>();
}

} // namespace ts::tamp
