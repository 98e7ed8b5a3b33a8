// SPDX-License-Identifier: Apache-2.0
#include "motion/arm_planner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <mutex>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include "core/rng.h"
#include "core/stopwatch.h"

namespace ts::motion {
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr ArmPlannerType kAllPlanners[] = {ArmPlannerType::RRTConnect, ArmPlannerType::RRT,
                                           ArmPlannerType::RRTstar};

void silenceOmpl() {
    static std::once_flag once;
    std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

const double* values(const ob::State* s) {
    return s->as<ob::RealVectorStateSpace::StateType>()->values;
}
double* values(ob::State* s) {
    return s->as<ob::RealVectorStateSpace::StateType>()->values;
}

// Uniform sampling from core::Rng instead of OMPL's process-global seed sequence.
class SeededSampler final : public ob::StateSampler {
public:
    SeededSampler(const ob::StateSpace* space, const JointSpace& joints, core::Rng& rng)
        : ob::StateSampler(space), joints_(joints), rng_(rng) {}

    void sampleUniform(ob::State* state) override {
        double* v = values(state);
        for (std::size_t i = 0; i < joints_.dimension(); ++i)
            v[i] = rng_.uniform(joints_.lower[i], joints_.upper[i]);
    }
    void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
        double* v = values(state);
        const double* c = values(near);
        for (std::size_t i = 0; i < joints_.dimension(); ++i)
            v[i] = std::clamp(rng_.uniform(c[i] - distance, c[i] + distance), joints_.lower[i],
                              joints_.upper[i]);
    }
    void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
        double* v = values(state);
        const double* c = values(mean);
        for (std::size_t i = 0; i < joints_.dimension(); ++i)
            v[i] = std::clamp(rng_.normal(c[i], stdDev), joints_.lower[i], joints_.upper[i]);
    }

private:
    const JointSpace& joints_;
    core::Rng& rng_;
};

class ValidityAdapter final : public ob::StateValidityChecker {
public:
    ValidityAdapter(const ob::SpaceInformationPtr& si, MotionChecker& checker, std::size_t dim)
        : ob::StateValidityChecker(si), checker_(checker), dim_(dim) {}
    bool isValid(const ob::State* state) const override {
        return checker_.stateValid(std::span<const double>(values(state), dim_));
    }

private:
    MotionChecker& checker_;
    std::size_t dim_;
};

class MotionAdapter final : public ob::MotionValidator {
public:
    MotionAdapter(const ob::SpaceInformationPtr& si, MotionChecker& checker, std::size_t dim)
        : ob::MotionValidator(si), checker_(checker), dim_(dim) {}

    bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
        const bool ok = checker_.motionValid(std::span<const double>(values(s1), dim_),
                                             std::span<const double>(values(s2), dim_));
        if (ok)
            ++valid_;
        else
            ++invalid_;
        return ok;
    }

    // Walks from s1 towards s2 in order and reports the last valid fraction.
    bool checkMotion(const ob::State* s1, const ob::State* s2,
                     std::pair<ob::State*, double>& lastValid) const override {
        const std::span<const double> a(values(s1), dim_), b(values(s2), dim_);
        const int steps =
            std::max(1, static_cast<int>(std::ceil(maxJointDelta(a, b) / checker_.resolution())));
        JointVector q(dim_);
        for (int k = 1; k <= steps; ++k) {
            const double t = static_cast<double>(k) / steps;
            for (std::size_t i = 0; i < dim_; ++i)
                q[i] = a[i] + t * (b[i] - a[i]);
            if (!checker_.stateValid(q)) {
                const double last = static_cast<double>(k - 1) / steps;
                if (lastValid.first)
                    si_->getStateSpace()->interpolate(s1, s2, last, lastValid.first);
                lastValid.second = last;
                ++invalid_;
                return false;
            }
        }
        ++valid_;
        return true;
    }

private:
    MotionChecker& checker_;
    std::size_t dim_;
};

// The planners keep a protected RNG (goal bias); these expose a re-seed.
class SeededRRTConnect final : public og::RRTConnect {
public:
    using og::RRTConnect::RRTConnect;
    void seed(std::uint32_t s) { rng_.setLocalSeed(s); }
};
class SeededRRT final : public og::RRT {
public:
    using og::RRT::RRT;
    void seed(std::uint32_t s) { rng_.setLocalSeed(s); }
};
class SeededRRTstar final : public og::RRTstar {
public:
    using og::RRTstar::RRTstar;
    void seed(std::uint32_t s) { rng_.setLocalSeed(s); }
};

std::string describeOutside(const JointSpace& space, std::span<const double> q) {
    for (std::size_t i = 0; i < q.size(); ++i)
        if (!(q[i] >= space.lower[i] - 1e-9 && q[i] <= space.upper[i] + 1e-9))
            return "joint '" + space.names[i] + "' = " + std::to_string(q[i]) + " is outside [" +
                   std::to_string(space.lower[i]) + ", " + std::to_string(space.upper[i]) + "]";
    return {};
}

std::string describePair(const std::optional<CollidingPair>& pair) {
    return pair ? " (" + pair->first + " touches " + pair->second + ")" : std::string();
}

ArmPlan failed(ArmPlanStatus status, std::string message) {
    ArmPlan p;
    p.status = status;
    p.message = std::move(message);
    return p;
}

} // namespace

const char* toString(ArmPlannerType type) {
    switch (type) {
    case ArmPlannerType::RRTConnect: return "RRTConnect";
    case ArmPlannerType::RRT: return "RRT";
    case ArmPlannerType::RRTstar: return "RRTstar";
    }
    return "?";
}

core::Result<ArmPlannerType> parseArmPlanner(std::string_view name) {
    std::string lower;
    for (char c : name)
        lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    if (lower == "rrtconnect" || lower == "rrt-connect") return ArmPlannerType::RRTConnect;
    if (lower == "rrt") return ArmPlannerType::RRT;
    if (lower == "rrtstar" || lower == "rrt*") return ArmPlannerType::RRTstar;
    return core::fail(core::badInput("unknown arm planner '" + std::string(name) +
                                     "' (expected RRTConnect, RRT or RRTstar)"));
}

std::span<const ArmPlannerType> allArmPlanners() {
    return kAllPlanners;
}

const char* toString(ArmPlanStatus status) {
    switch (status) {
    case ArmPlanStatus::Solved: return "solved";
    case ArmPlanStatus::StartInvalid: return "start invalid";
    case ArmPlanStatus::GoalInvalid: return "goal invalid";
    case ArmPlanStatus::BadRequest: return "bad request";
    case ArmPlanStatus::Timeout: return "timeout";
    case ArmPlanStatus::Cancelled: return "cancelled";
    case ArmPlanStatus::Internal: return "internal error";
    }
    return "?";
}

core::Error ArmPlan::error() const {
    core::ErrorCode code = core::ErrorCode::Internal;
    switch (status) {
    case ArmPlanStatus::Solved: code = core::ErrorCode::Internal; break;
    case ArmPlanStatus::StartInvalid:
    case ArmPlanStatus::GoalInvalid: code = core::ErrorCode::Unsolvable; break;
    case ArmPlanStatus::BadRequest: code = core::ErrorCode::BadInput; break;
    case ArmPlanStatus::Timeout: code = core::ErrorCode::Limit; break;
    case ArmPlanStatus::Cancelled: code = core::ErrorCode::Cancelled; break;
    case ArmPlanStatus::Internal: code = core::ErrorCode::Internal; break;
    }
    return core::Error(code, "arm path: " + message);
}

ArmPlanner::ArmPlanner(JointSpace space, StateValidity& validity, double motionResolution)
    : space_(std::move(space)), validity_(&validity),
      resolution_(motionResolution > 0 ? motionResolution : 0.02) {
    silenceOmpl();
}

namespace {

/// A validity checker in scaled coordinates x = q * w over one in joint units.
class ScaledValidity final : public StateValidity {
public:
    ScaledValidity(StateValidity& inner, std::vector<double> w)
        : inner_(&inner), w_(std::move(w)), q_(w_.size()) {}
    [[nodiscard]] bool valid(std::span<const double> x) override {
        return inner_->valid(unscale(x));
    }
    [[nodiscard]] std::optional<CollidingPair> explain(std::span<const double> x) override {
        return inner_->explain(unscale(x));
    }

private:
    std::span<const double> unscale(std::span<const double> x) {
        for (std::size_t i = 0; i < w_.size(); ++i)
            q_[i] = x[i] / w_[i];
        return q_;
    }
    StateValidity* inner_;
    std::vector<double> w_;
    JointVector q_;
};

JointVector scaled(std::span<const double> q, std::span<const double> w) {
    JointVector x(q.size());
    for (std::size_t i = 0; i < q.size(); ++i)
        x[i] = q[i] * w[i];
    return x;
}
JointVector unscaled(std::span<const double> x, std::span<const double> w) {
    JointVector q(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        q[i] = x[i] / w[i];
    return q;
}

} // namespace

ArmPlan ArmPlanner::plan(const ArmPlanRequest& request) {
    if (!request.timeMetric || !space_.validate() || !space_.stepScale.empty())
        return planDirect(request);
    // The search in joint units (its nearest-neighbour metric and step are tuned there, and
    // a time metric would let the slow torso dominate every distance), the post-processing
    // in time coordinates x_j = q_j / v_j: shortcuts and the energy pass then minimise time.
    ArmPlanRequest search = request;
    search.smoothing.shortcut = false;
    search.smoothing.minimiseEnergy = false;
    search.timeTrajectory = false;
    ArmPlan p = planDirect(search);
    if (!p.solved()) return p;

    const std::size_t dim = space_.dimension();
    std::vector<double> w(dim);
    JointSpace timeSpace = space_;
    timeSpace.stepScale.assign(dim, 1.0);
    for (std::size_t j = 0; j < dim; ++j) {
        w[j] = 1.0 / space_.maxVelocity[j];
        timeSpace.lower[j] = space_.lower[j] * w[j];
        timeSpace.upper[j] = space_.upper[j] * w[j];
        timeSpace.maxVelocity[j] = 1.0;
        timeSpace.stepScale[j] = w[j];
    }
    ScaledValidity validity(*validity_, w);
    MotionChecker checker(timeSpace, validity, resolution_);
    const std::uint64_t searchChecks = p.validityChecks;
    const auto finish = [&](ArmPlan out) {
        out.validityChecks = searchChecks + checker.checks();
        return out;
    };

    core::Stopwatch smoothClock;
    JointPath path;
    for (const auto& q : p.rawPath)
        path.push_back(scaled(q, w));
    // The same stream planDirect smooths with, so a seed still fixes the whole result.
    core::Rng smoothRng = core::Rng(request.seed).fork("arm-smoothing");
    const auto smoothDeadline =
        core::Deadline::threadCpu(request.smoothingTimeLimit, request.cancel);
    p.smoothing = smoothPath(path, checker, smoothRng, request.smoothing, smoothDeadline);
    p.smoothingTime = smoothClock.seconds();
    p.smoothingChecks = checker.checks();
    if (request.cancel.cancelled()) {
        p.status = ArmPlanStatus::Cancelled;
        p.message = "cancelled while smoothing";
        return finish(std::move(p));
    }
    if (request.timeTrajectory) {
        core::Stopwatch timingClock;
        auto timed = timeParametrize(path, timeSpace, request.timing, &checker);
        p.timingTime = timingClock.seconds();
        if (!timed) {
            p.status = ArmPlanStatus::Internal;
            p.message = "timing: " + timed.error().message;
            return finish(std::move(p));
        }
        std::vector<JointVector> pos, vel;
        for (const auto& x : timed->knotPositions())
            pos.push_back(unscaled(x, w));
        for (const auto& x : timed->knotVelocities())
            vel.push_back(unscaled(x, w));
        p.trajectory = JointTrajectory(timed->knotTimes(), std::move(pos), std::move(vel));
    }
    p.path.clear();
    for (const auto& x : path)
        p.path.push_back(unscaled(x, w));
    // The ends exactly as the search gave them (scaling there and back may round).
    p.path.front() = p.rawPath.front();
    p.path.back() = p.rawPath.back();
    return finish(std::move(p));
}

ArmPlan ArmPlanner::planDirect(const ArmPlanRequest& request) {
    core::Stopwatch clock;
    if (auto ok = space_.validate(); !ok)
        return failed(ArmPlanStatus::BadRequest, ok.error().message);
    const std::size_t dim = space_.dimension();
    const auto finite = [](std::span<const double> q) {
        return std::all_of(q.begin(), q.end(), [](double x) { return std::isfinite(x); });
    };
    if (request.start.size() != dim || !finite(request.start))
        return failed(ArmPlanStatus::BadRequest,
                      "start has " + std::to_string(request.start.size()) +
                          " finite joint values, expected " + std::to_string(dim));
    if (request.goals.empty()) return failed(ArmPlanStatus::BadRequest, "no goal configuration");
    for (const auto& g : request.goals)
        if (g.size() != dim || !finite(g))
            return failed(ArmPlanStatus::BadRequest, "a goal has " + std::to_string(g.size()) +
                                                         " finite joint values, expected " +
                                                         std::to_string(dim));
    if (!(request.timeLimit > 0))
        return failed(ArmPlanStatus::BadRequest, "time limit must be positive");

    MotionChecker checker(space_, *validity_, resolution_);
    ArmPlan result;
    const auto finish = [&](ArmPlan p) {
        p.validityChecks = checker.checks();
        return p;
    };

    if (auto why = describeOutside(space_, request.start); !why.empty())
        return finish(failed(ArmPlanStatus::StartInvalid, "start: " + why));
    if (!checker.stateValid(request.start)) {
        ArmPlan p = failed(ArmPlanStatus::StartInvalid, "start configuration is in collision");
        p.collision = validity_->explain(request.start);
        p.message += describePair(p.collision);
        return finish(std::move(p));
    }
    std::vector<std::size_t> goalIds;
    std::string goalWhy;
    std::optional<CollidingPair> goalPair;
    for (std::size_t i = 0; i < request.goals.size(); ++i) {
        const auto& g = request.goals[i];
        if (auto why = describeOutside(space_, g); !why.empty()) {
            if (goalWhy.empty()) goalWhy = "goal: " + why;
            continue;
        }
        if (!checker.stateValid(g)) {
            if (goalWhy.empty()) {
                goalPair = validity_->explain(g);
                goalWhy = "goal configuration is in collision" + describePair(goalPair);
            }
            continue;
        }
        goalIds.push_back(i);
    }
    if (goalIds.empty()) {
        ArmPlan p = failed(ArmPlanStatus::GoalInvalid, goalWhy);
        p.collision = goalPair;
        return finish(std::move(p));
    }

    // CPU time of this thread: a seed gives the same search on a loaded machine.
    const auto deadline = core::Deadline::threadCpu(request.timeLimit, request.cancel);
    const core::Rng root(request.seed);
    core::Rng samplerRng = root.fork("arm-sampler");
    core::Rng plannerRng = root.fork("arm-planner");
    core::Rng smoothRng = root.fork("arm-smoothing");

    // Direct connection first: common for short moves and saves building a tree.
    JointPath raw;
    for (std::size_t id : goalIds)
        if (checker.motionValid(request.start, request.goals[id])) {
            raw = {request.start, request.goals[id]};
            result.goalIndex = id;
            break;
        }

    if (raw.empty()) {
        try {
            auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dim));
            ob::RealVectorBounds bounds(static_cast<unsigned>(dim));
            for (std::size_t i = 0; i < dim; ++i) {
                bounds.setLow(static_cast<unsigned>(i), space_.lower[i]);
                // OMPL rejects empty ranges; a locked joint gets a sliver it never samples.
                bounds.setHigh(static_cast<unsigned>(i),
                               std::max(space_.upper[i], space_.lower[i] + 1e-12));
            }
            space->setBounds(bounds);
            const JointSpace& joints = space_;
            space->setStateSamplerAllocator([&joints, &samplerRng](const ob::StateSpace* s) {
                return std::make_shared<SeededSampler>(s, joints, samplerRng);
            });
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(std::make_shared<ValidityAdapter>(si, checker, dim));
            si->setMotionValidator(std::make_shared<MotionAdapter>(si, checker, dim));
            si->setup();

            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            {
                ob::ScopedState<> s(space);
                for (std::size_t i = 0; i < dim; ++i)
                    s[i] = request.start[i];
                pdef->addStartState(s);
            }
            auto goal = std::make_shared<ob::GoalStates>(si);
            for (std::size_t id : goalIds) {
                ob::ScopedState<> g(space);
                for (std::size_t i = 0; i < dim; ++i)
                    g[i] = request.goals[id][i];
                goal->addState(g);
            }
            pdef->setGoal(goal);

            const auto ompSeed = static_cast<std::uint32_t>(plannerRng.next() >> 32);
            ob::PlannerPtr planner;
            bool optimizing = false;
            switch (request.planner) {
            case ArmPlannerType::RRTConnect: {
                auto p = std::make_shared<SeededRRTConnect>(si);
                p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
                p->seed(ompSeed);
                planner = p;
                break;
            }
            case ArmPlannerType::RRT: {
                auto p = std::make_shared<SeededRRT>(si);
                p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
                p->setGoalBias(0.1);
                p->seed(ompSeed);
                planner = p;
                break;
            }
            case ArmPlannerType::RRTstar: {
                auto p = std::make_shared<SeededRRTstar>(si);
                p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
                p->setGoalBias(0.1);
                p->seed(ompSeed);
                planner = p;
                optimizing = true;
                pdef->setOptimizationObjective(
                    std::make_shared<ob::PathLengthOptimizationObjective>(si));
                break;
            }
            }
            // An optimising planner refines for a bounded number of iterations after its
            // first solution. RRT* polls the condition once per iteration, so counting polls
            // counts iterations.
            double firstSolution = -1;
            long pollsAfterFirst = 0;
            if (optimizing)
                pdef->setIntermediateSolutionCallback(
                    [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) {
                        if (firstSolution < 0) firstSolution = deadline.elapsed();
                    });
            planner->setProblemDefinition(pdef);
            planner->setup();
            const double optTime = std::max(0.0, request.optimizationTime);
            ob::PlannerTerminationCondition ptc([&] {
                if (deadline.stop()) return true;
                if (firstSolution < 0) return false;
                return ++pollsAfterFirst > request.optimizationIterations ||
                       deadline.elapsed() - firstSolution >= optTime;
            });
            const ob::PlannerStatus status = planner->solve(ptc);
            result.planningTime = clock.seconds();
            if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
                if (request.cancel.cancelled())
                    return finish(failed(ArmPlanStatus::Cancelled, "cancelled while planning"));
                if (status == ob::PlannerStatus::TIMEOUT ||
                    status == ob::PlannerStatus::APPROXIMATE_SOLUTION || deadline.expired())
                    return finish(failed(ArmPlanStatus::Timeout,
                                         "no path within " + std::to_string(request.timeLimit) +
                                             " s (" + toString(request.planner) + ")"));
                return finish(
                    failed(ArmPlanStatus::Internal, std::string("OMPL: ") + status.asString()));
            }
            auto* geometric = pdef->getSolutionPath()->as<og::PathGeometric>();
            for (const ob::State* s : geometric->getStates())
                raw.emplace_back(values(s), values(s) + dim);
        } catch (const std::exception& e) {
            return finish(failed(ArmPlanStatus::Internal, std::string("OMPL: ") + e.what()));
        }
        // OMPL's path ends at the goal state it reached; pin both ends exactly.
        raw.front() = request.start;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t id : goalIds) {
            const double d = jointDistance(raw.back(), request.goals[id]);
            if (d < best) {
                best = d;
                result.goalIndex = id;
            }
        }
        raw.back() = request.goals[result.goalIndex];
    }
    result.planningTime = clock.seconds();
    result.planningChecks = checker.checks();
    result.rawPath = raw;

    core::Stopwatch smoothClock;
    JointPath path = raw;
    const auto smoothDeadline =
        core::Deadline::threadCpu(request.smoothingTimeLimit, request.cancel);
    result.smoothing = smoothPath(path, checker, smoothRng, request.smoothing, smoothDeadline);
    result.smoothingTime = smoothClock.seconds();
    result.smoothingChecks = checker.checks() - result.planningChecks;
    if (request.cancel.cancelled())
        return finish(failed(ArmPlanStatus::Cancelled, "cancelled while smoothing"));
    result.path = path;

    if (request.timeTrajectory) {
        core::Stopwatch timingClock;
        auto timed = timeParametrize(path, space_, request.timing, &checker);
        result.timingTime = timingClock.seconds();
        if (!timed)
            return finish(failed(ArmPlanStatus::Internal, "timing: " + timed.error().message));
        result.trajectory = std::move(*timed);
    }
    result.status = ArmPlanStatus::Solved;
    result.message = "solved";
    return finish(std::move(result));
}

} // namespace ts::motion
