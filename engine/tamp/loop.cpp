// SPDX-License-Identifier: Apache-2.0
#include "tamp/loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

#include "core/rng.h"
#include "core/stopwatch.h"

namespace ts::tamp {

core::Result<SymbolicState> buildSymbolicState(const WorldSnapshot& world,
                                               const std::vector<Atom>& goal) {
    SymbolicState s;
    std::set<std::string> referenced, destinations;
    for (const auto& it : world.items)
        if (!it.reference.empty()) referenced.insert(it.reference);
    for (const auto& g : goal)
        if (g.positive && g.predicate == "attached_to" && g.args.size() == 2)
            destinations.insert(g.args[1]);
    for (const auto& it : world.items) {
        const bool support = it.support || referenced.contains(it.name) ||
                             (it.surface && destinations.contains(it.name));
        if (auto st = s.addItem(it.name, it.graspable, support); !st)
            return std::unexpected(st.error());
    }
    if (auto st = s.addArm(world.arm); !st) return std::unexpected(st.error());
    for (const auto& it : world.items) {
        if (it.reference.empty()) continue;
        if (!s.typeOf(it.reference) || s.typeOf(it.reference) != SymbolicState::Type::Item)
            return core::fail(
                core::badInput("item '" + it.name + "' rests on unknown '" + it.reference + "'"));
        std::string pos = it.name + "_pos";
        if (s.hasObject(pos)) pos = s.freshName(it.name + "_pos");
        if (auto st = s.addArmPos(pos, ArmPosInfo{it.reference, it.position, it.yaw, false, ""});
            !st)
            return std::unexpected(st.error());
        s.set({"attached_to", {it.name, it.reference}}, true);
        s.set({"obj_at", {it.name, pos}}, true);
    }
    for (const auto& it : world.items)
        if (it.graspable) s.set({"graspable", {it.name}}, true);
    if (auto st = s.addBasePos(kStartBase, BasePosInfo{world.base, {}}); !st)
        return std::unexpected(st.error());
    s.setBasePose(kIkBase, world.base);
    s.set({"base_at", {kStartBase}}, true);
    s.set({"arm_at", {kUpPos}}, true);
    s.set({"arm_conf", {kUpPos}}, true);
    s.set({"free", {world.arm}}, true);
    return s;
}

core::Result<std::vector<Atom>> parseGoal(const std::vector<std::string>& atoms) {
    std::vector<Atom> goal;
    for (const auto& text : atoms) {
        auto a = parseAtom(text);
        if (!a) return std::unexpected(a.error());
        goal.push_back(std::move(*a));
    }
    return goal;
}

std::string planText(const std::vector<std::string>& plan) {
    std::string s;
    for (const auto& p : plan)
        s += p + "\n";
    s += "; cost = " + std::to_string(plan.size()) + " (unit cost)\n";
    return s;
}

std::optional<std::string> pinMiss(const ItemInfo& it, const ArmPosInfo& pin) {
    const double d = std::hypot(it.position.x - pin.position.x, it.position.y - pin.position.y,
                                it.position.z - pin.position.z);
    auto fixed = [](double v, int digits) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.*f", digits, v);
        return std::string(buf);
    };
    if (d > kPinPositionTolerance)
        return it.name + " ended " + fixed(d, 3) + " m from its pinned placement (tolerance " +
               fixed(kPinPositionTolerance, 3) + " m)";
    if (it.yawPeriod > 0) {
        const double turn = std::abs(std::remainder(it.yaw - pin.yaw, it.yawPeriod));
        if (turn > kPinYawTolerance)
            return it.name + " ended turned " + fixed(turn * 180 / std::numbers::pi, 1) +
                   " deg from its pinned heading (tolerance " +
                   fixed(kPinYawTolerance * 180 / std::numbers::pi, 1) + " deg)";
    }
    return std::nullopt;
}

core::Result<std::vector<Atom>>
addPinnedPositions(SymbolicState& state, const WorldSnapshot& world,
                   const std::map<std::string, world::GoalPin>& pins, const Backend& backend,
                   const std::vector<Atom>& goal) {
    std::vector<Atom> out;
    for (const auto& [item, pin] : pins) {
        const auto attached = std::ranges::find_if(goal, [&](const Atom& g) {
            return g.positive && g.predicate == "attached_to" && g.args.size() == 2 &&
                   g.args[0] == item;
        });
        if (attached == goal.end())
            return core::fail(core::badInput("the pinned placement of " + item +
                                             " has no goal (attached_to " + item + " ...)"));
        const std::string& support = attached->args[1];
        const std::string what = "the pinned placement of " + item + " on " + support;
        auto info = backend.resolvePin(item, support, pin);
        if (!info) return core::fail(core::badInput(what + " is refused: " + info.error().message));
        info->support = support;
        info->pinnedFor = item;
        info->sampled = false;
        std::string name = "pinned_" + item + "_pos";
        if (state.hasObject(name)) name = state.freshName(name);
        if (auto st = state.addArmPos(name, *info); !st) return std::unexpected(st.error());
        const auto it = std::ranges::find(world.items, item, &ItemInfo::name);
        const bool there =
            state.holds(*attached) && it != world.items.end() && !pinMiss(*it, *info);
        if (there) {
            state.set({"obj_at", {item, state.positionOf(item)}}, false);
            state.set({"obj_at", {item, name}}, true);
        } else {
            state.set({"free_pos", {support, name}}, true);
        }
        out.push_back({"obj_at", {item, name}});
    }
    return out;
}

namespace {

/// The state the loop starts from: the backend's world as symbols, the goal checked against
/// the domain, the pins' positions. `goal` gets the pins' obj_at atoms.
core::Result<SymbolicState> startState(const WorldSnapshot& world, const Backend& backend,
                                       const SolveOptions& options, std::vector<Atom>& goal,
                                       std::vector<Atom>& pinAtoms) {
    auto state = buildSymbolicState(world, options.goal);
    if (!state) return std::unexpected(state.error());
    if (auto st = state->validateGoal(options.goal); !st)
        return core::fail(core::badInput(st.error().message));
    goal = options.goal;
    auto pins = addPinnedPositions(*state, world, options.pins, backend, options.goal);
    if (!pins) return std::unexpected(pins.error());
    pinAtoms = *pins;
    goal.insert(goal.end(), pins->begin(), pins->end());
    return state;
}

} // namespace

core::Result<std::string> initialProblem(const Backend& backend, const SolveOptions& options,
                                         const std::string& problemName) {
    std::vector<Atom> goal, pinAtoms;
    auto state = startState(backend.snapshot(), backend, options, goal, pinAtoms);
    if (!state) return std::unexpected(state.error());
    return state->problemText(goal, problemName, true); // as the loop writes it
}

namespace {

constexpr std::size_t kSpareFreePositions = 3;
/// Cap of one task-planner call: the larger of these seconds and this share of the budget.
constexpr double kPlannerCallSeconds = 6.0;
constexpr double kPlannerCallShare = 0.02;

class Loop {
public:
    Loop(Backend& backend, TaskPlanner& planner, const std::string& domain,
         const SolveOptions& options, const EventSink& sink)
        : backend_(backend), planner_(planner), domain_(domain), options_(options), sink_(sink),
          deadline_(options.timeoutSeconds, options.cancel),
          sampler_(core::Rng(options.seed).fork("tamp.sampler")) {
        memory_.maxBasePoses = options.maxBasePoses;
    }

    SolveResult run() {
        SolveResult result = runInner();
        result.record.status = result.status;
        result.record.message = result.message;
        record_.totals.wall = wall_.seconds();
        record_.totals.learnedFacts = learnedCount_;
        record_.totals.iterations = static_cast<int>(record_.iterations.size());
        record_.status = result.status;
        record_.message = result.message;
        result.record = std::move(record_);
        result.finalState = state_;
        Event e = event(EventKind::Finished);
        e.text = toString(result.status);
        e.reason = result.message;
        e.seconds = result.record.totals.wall;
        emit(std::move(e));
        return result;
    }

private:
    Backend& backend_;
    TaskPlanner& planner_;
    const std::string& domain_;
    const SolveOptions& options_;
    const EventSink& sink_;
    core::Deadline deadline_;
    core::Rng sampler_;
    core::Stopwatch wall_;
    SymbolicState state_;
    ExecutionRecord record_;
    InferenceMemory memory_;
    int iteration_ = 0;
    int learnedCount_ = 0;
    std::vector<Atom> goal_;       ///< options_.goal plus (obj_at item pin) per pinned placement
    std::vector<Atom> pinAtoms_;   ///< (obj_at item pinned_item_pos) per pin
    bool replanAfterStep_ = false; ///< a step was rerouted off another item's pin
    double clock_ = 0.0;           // trajectory time axis

    Event event(EventKind kind) const {
        Event e;
        e.kind = kind;
        e.iteration = iteration_;
        e.wallTime = wall_.seconds();
        return e;
    }
    void emit(Event e) const {
        if (sink_) sink_(e);
    }

    static SolveResult finish(SolveStatus status, std::string message,
                              core::ErrorCode code = core::ErrorCode::Internal) {
        SolveResult r;
        r.status = status;
        r.message = std::move(message);
        r.errorCode = code;
        return r;
    }

    std::optional<SolveResult> stopped() const {
        if (deadline_.cancelled()) return finish(SolveStatus::Cancelled, "cancelled");
        if (deadline_.expired())
            return finish(SolveStatus::Timeout,
                          "the time budget of " + std::to_string(options_.timeoutSeconds) +
                              " s ran out after " + std::to_string(iteration_) + " iterations");
        return std::nullopt;
    }

    double remaining() const {
        if (options_.timeoutSeconds <= 0) return 0.0;
        return std::max(0.01, options_.timeoutSeconds - deadline_.elapsed());
    }

    IterationRecord& current() { return record_.iterations.back(); }

    void learn(const Inference& inf) {
        applyInference(inf, state_);
        if (inf.clearBlocks) {
            Event e = event(EventKind::FactLearned);
            e.text = "(cleared all block facts)";
            e.reason = inf.reason;
            emit(std::move(e));
            current().learned.push_back("(cleared all block facts)");
        }
        for (const auto& a : inf.learned) {
            ++learnedCount_;
            Event e = event(EventKind::FactLearned);
            e.text = a.toString();
            e.reason = inf.reason;
            emit(std::move(e));
            current().learned.push_back(a.toString());
        }
    }

    std::vector<Vec3> reservedOn(const std::string& support) const {
        std::vector<Vec3> out;
        for (const auto& p : state_.freePositions(support))
            out.push_back(state_.armPos(p)->position);
        for (const auto& [item, pos] : state_.itemsOn(support))
            if (const ArmPosInfo* info = state_.armPos(pos)) out.push_back(info->position);
        return out;
    }

    /// Some support has fewer free positions than goal items still to be placed on it.
    bool shortOfPlacePositions() const {
        std::map<std::string, std::size_t> demand;
        for (const auto& g : goal_)
            if (g.positive && g.predicate == "attached_to" && g.args.size() == 2 &&
                state_.isSupport(g.args[1]) && !state_.holds(g))
                ++demand[g.args[1]];
        for (const auto& [support, n] : demand)
            if (state_.freePositions(support).size() < n) return true;
        return false;
    }

    /// Goal items still to be placed on `support`.
    std::size_t goalDemand(const std::string& support) const {
        std::size_t n = 0;
        for (const auto& g : goal_)
            if (g.positive && g.predicate == "attached_to" && g.args.size() == 2 &&
                g.args[1] == support && !state_.holds(g))
                ++n;
        return n;
    }

    /// Samples the requested poses, adds them as objects; returns the new names. Unless
    /// `always`, a place position is only added while its support has fewer than the goal's
    /// demand plus kSpareFreePositions free positions: unused promises crowd the surface
    /// (every later sample keeps clear of them) and multiply the planner's ground actions.
    std::vector<std::string> sample(const std::vector<SampleRequest>& requests,
                                    bool always = false) {
        core::Stopwatch sw;
        std::vector<std::string> names;
        std::vector<std::string> failed;
        for (const auto& r : requests) {
            if (deadline_.stop()) break;
            if (!always && r.kind == SampleRequest::Kind::PlacePosition &&
                state_.freePositions(r.support).size() >=
                    goalDemand(r.support) + kSpareFreePositions + state_.blockFacts().size())
                continue;
            if (r.kind == SampleRequest::Kind::BasePose) {
                auto pose = backend_.sampleBasePose(r.support, sampler_);
                if (!pose) {
                    failed.push_back("base pose near " + r.support);
                    continue;
                }
                std::string name = state_.freshName("random_" + r.support + "_base");
                if (state_.addBasePos(name, BasePosInfo{*pose, r.support})) names.push_back(name);
            } else {
                auto info = backend_.samplePlacePosition(r.item, r.support, reservedOn(r.support),
                                                         sampler_);
                if (!info) {
                    failed.push_back("place position on " + r.support);
                    continue;
                }
                info->sampled = true;
                info->support = r.support;
                std::string name = state_.freshName("random_" + r.support + "_pos");
                if (state_.addArmPos(name, *info)) {
                    state_.set({"free_pos", {r.support, name}}, true);
                    names.push_back(name);
                }
            }
        }
        record_.totals.sampling += sw.seconds();
        if (!names.empty() || !failed.empty()) {
            Event e = event(EventKind::PosesSampled);
            e.names = names;
            e.text = std::to_string(names.size()) + " new pose(s)";
            if (!failed.empty()) {
                e.reason = "no room for:";
                for (const auto& f : failed)
                    e.reason += " " + f + ";";
            }
            emit(std::move(e));
        }
        if (!record_.iterations.empty())
            for (const auto& n : names)
                current().sampled.push_back(n);
        return names;
    }

    void recordTrajectory(ActionTrajectory tr, const ActionCall& call) {
        tr.action = call.toString();
        tr.iteration = iteration_;
        if (tr.endTime < tr.startTime) tr.endTime = tr.startTime;
        clock_ = std::max(clock_, tr.endTime);
        record_.totals.trajectoryDuration = clock_;
        record_.trajectories.push_back(std::move(tr));
    }

    ActionOutcome dispatch(const ActionCall& call) {
        if (call.name == "pick") {
            PickRequest r{call.arg(0), call.arg(1), call.arg(2), {}, clock_};
            if (const ArmPosInfo* p = state_.armPos(call.arg(3))) r.itemPosition = p->position;
            return backend_.pick(r, deadline_);
        }
        if (call.name == "place") {
            PlaceRequest r{call.arg(0), call.arg(1), call.arg(2), {}, 0.0, clock_, false};
            if (const ArmPosInfo* p = state_.armPos(call.arg(3))) {
                r.position = p->position;
                r.yaw = p->yaw;
                r.pinned = !p->pinnedFor.empty();
            }
            return backend_.place(r, deadline_);
        }
        if (call.name == "move_base") {
            MoveBaseRequest r;
            r.startTime = clock_;
            if (const BasePosInfo* b = state_.basePos(call.arg(1))) r.target = b->pose;
            return backend_.moveBase(r, deadline_);
        }
        if (call.name == "move_arm") return backend_.moveArm({call.arg(1), clock_}, deadline_);
        ActionOutcome o;
        o.failure = {FailureKind::InvalidRequest, "unknown action " + call.name, {}};
        return o;
    }

    /// Executes one plan step, with the place retries of Table 2. Returns the inference
    /// when it finally fails; nullopt on success.
    std::optional<Inference> execute(ActionCall call, int index) {
        memory_.placeRetries = 0;
        replanAfterStep_ = false;
        if (call.name == "place") {
            // A pin is reserved for its item: the planner does not know that (free_pos is
            // per support), so another item headed there goes to a fresh spot instead and
            // the rest of the plan is made again.
            const ArmPosInfo* p = state_.armPos(call.arg(3));
            if (p && !p->pinnedFor.empty() && p->pinnedFor != call.arg(0)) {
                auto names =
                    sample({{SampleRequest::Kind::PlacePosition, call.arg(1), call.arg(0)}}, true);
                if (names.empty()) {
                    Inference inf;
                    inf.reason = call.arg(3) + " is pinned for " + p->pinnedFor +
                                 " and there is no other spot for " + call.arg(0) + " on " +
                                 call.arg(1);
                    for (const auto& sup : state_.supports())
                        if (sup != call.arg(1))
                            inf.samples.push_back(
                                {SampleRequest::Kind::PlacePosition, sup, call.arg(0)});
                    current().failedAction = call.toString();
                    current().failure = inf.reason;
                    return inf;
                }
                call.args[3] = names.front();
                replanAfterStep_ = true;
            }
        }
        while (true) {
            Event started = event(EventKind::ActionStarted);
            started.text = call.toString();
            started.actionIndex = index;
            emit(std::move(started));
            ActionOutcome out = dispatch(call);
            record_.totals.ik += out.times.ik;
            record_.totals.armPlanning += out.times.armPlanning;
            record_.totals.basePlanning += out.times.basePlanning;
            if (out.ok) {
                if (auto st = state_.apply(call); !st) {
                    Inference inf;
                    inf.verdict = Verdict::Unsolvable;
                    inf.reason = "internal: the executed step disagrees with the symbolic state: " +
                                 st.error().message;
                    return inf;
                }
                if (call.name == "pick" || call.name == "place") {
                    state_.setBasePose(kIkBase, out.finalBase);
                    state_.resetBaseFacts(kIkBase);
                }
                if (call.name == "pick")
                    if (const ArmPosInfo* p = state_.armPos(call.arg(3));
                        p && !p->pinnedFor.empty())
                        state_.set({"free_pos", {call.arg(1), call.arg(3)}}, true); // reserved
                recordTrajectory(std::move(out.trajectory), call);
                record_.executedPlan.push_back(call.toString());
                ++record_.totals.actions;
                Event e = event(EventKind::ActionSucceeded);
                e.text = call.toString();
                e.actionIndex = index;
                emit(std::move(e));
                return std::nullopt;
            }
            Event failed = event(EventKind::ActionFailed);
            failed.text = call.toString();
            failed.reason = std::string(toString(out.failure.kind)) +
                            (out.failure.reason.empty() ? "" : ": " + out.failure.reason);
            failed.names = out.failure.collidingItems;
            failed.actionIndex = index;
            emit(std::move(failed));
            if (out.failure.kind == FailureKind::Cancelled || deadline_.cancelled()) {
                Inference inf;
                inf.verdict = Verdict::Unsolvable;
                inf.reason = "cancelled";
                return inf;
            }
            Inference inf = inferFromFailure(call, out.failure, state_, memory_);
            if (out.failure.kind == FailureKind::NoIk &&
                (call.name == "pick" || (call.name == "place" && inf.verdict == Verdict::Replan)))
                ++memory_.noIkBases[call.arg(0)];
            if (out.failure.kind == FailureKind::IkCollidesWithReference &&
                inf.verdict == Verdict::Replan)
                ++memory_.referenceBases[call.arg(0)];
            if (out.failure.kind == FailureKind::NoArmPath && inf.verdict == Verdict::Replan)
                ++memory_.armPathBases[call.arg(0)];
            if (inf.doubleBlocking) ++memory_.doubleBlocks;
            if (inf.clearBlocks) memory_.doubleBlocks = 0;
            if (inf.verdict == Verdict::RetryPlace) {
                ++memory_.placeRetries;
                // The refused spot is retired: with the base free to move (IK with base) it
                // is the spot, not the start pose, that cannot be reached.
                state_.set({"free_pos", {call.arg(1), call.arg(3)}}, false);
                auto names = sample(inf.samples, true);
                if (names.empty() || deadline_.stop()) {
                    // No new position fits here: fall through to the base-pose rule.
                    memory_.placeRetries = kMaxPlaceRetries;
                    inf = inferFromFailure(call, out.failure, state_, memory_);
                } else {
                    call.args[3] = names.front();
                    continue;
                }
            }
            current().failedAction = call.toString();
            current().failure = inf.reason.empty() ? failedReason(out.failure) : inf.reason;
            return inf;
        }
    }

    static std::string failedReason(const ActionFailure& f) {
        return std::string(toString(f.kind)) + (f.reason.empty() ? "" : ": " + f.reason);
    }

    /// "; what stood in the way: grasping cube collides with wall_w; ..." from the refusals
    /// of the iterations so far (each reason once, the latest last), or "" when none.
    std::string culprits() const {
        std::vector<std::string> seen;
        for (const auto& it : record_.iterations)
            if (!it.failure.empty()) {
                std::erase(seen, it.failure);
                seen.push_back(it.failure);
            }
        if (seen.empty()) return {};
        constexpr std::size_t kShown = 3;
        std::string s = "; what stood in the way: ";
        const std::size_t from = seen.size() > kShown ? seen.size() - kShown : 0;
        for (std::size_t i = from; i < seen.size(); ++i)
            s += (i == from ? "" : "; ") + seen[i];
        return s;
    }

    /// Every pinned item within tolerance of its pin, in the backend's geometry.
    GoalCheck checkPins() const {
        if (pinAtoms_.empty()) return {true, {}};
        const WorldSnapshot now = backend_.snapshot();
        for (const Atom& p : pinAtoms_) {
            const auto it = std::ranges::find(now.items, p.args[0], &ItemInfo::name);
            if (it == now.items.end()) return {false, p.args[0] + " is gone"};
            if (const ArmPosInfo* info = state_.armPos(p.args[1]))
                if (auto miss = pinMiss(*it, *info)) return {false, *miss};
        }
        return {true, {}};
    }

    SolveResult runInner() {
        record_.world = options_.worldName;
        record_.seed = options_.seed;
        record_.optimal = options_.optimal;
        record_.domainText = domain_;
        for (const auto& g : options_.goal)
            record_.goal.push_back(g.toString());

        WorldSnapshot world = backend_.snapshot();
        record_.initialBase = world.base;
        for (const auto& it : world.items)
            record_.initialItems.push_back({it.name, it.reference, it.position, it.yaw});
        auto built = startState(world, backend_, options_, goal_, pinAtoms_);
        if (!built) return finish(SolveStatus::Failed, built.error().message, built.error().code);
        state_ = std::move(*built);
        for (const Atom& at : pinAtoms_)
            record_.goal.push_back(at.toString());
        for (const auto& g : options_.goal) {
            if (g.predicate != "attached_to" || !g.positive) continue;
            const std::string &item = g.args[0], &support = g.args[1];
            if (state_.holds(g)) continue;
            if (!state_.isGraspable(item))
                return finish(SolveStatus::Unsolvable, "the goal " + g.toString() +
                                                           " cannot be reached: " + item +
                                                           " is not graspable");
            if (state_.typeOf(support) == SymbolicState::Type::Item && !state_.isSupport(support))
                return finish(SolveStatus::Unsolvable, "the goal " + g.toString() +
                                                           " cannot be reached: " + support +
                                                           " has no surface to place on");
            if (auto why = backend_.provablyUnreachable(item, support))
                return finish(SolveStatus::Unsolvable,
                              "the goal " + g.toString() + " cannot be reached: " + *why);
        }

        int noPlanRounds = 0;
        while (true) {
            if (auto s = stopped()) return *s;
            if (state_.goalHolds(goal_)) {
                GoalCheck check = backend_.checkGoal(goal_);
                if (check.ok) check = checkPins();
                if (check.ok)
                    return finish(SolveStatus::Solved,
                                  "the goal holds after " + std::to_string(iteration_) +
                                      " iteration(s) and " +
                                      std::to_string(record_.totals.actions) + " action(s)");
                return finish(SolveStatus::Failed,
                              "the goal holds symbolically but not in geometry: " + check.reason);
            }
            if (iteration_ >= options_.maxIterations)
                return finish(SolveStatus::GaveUp,
                              "gave up after " + std::to_string(iteration_) +
                                  " iterations of planning and inference" + culprits() +
                                  "; the limit is " + std::to_string(options_.maxIterations) +
                                  " iterations, raise it with --max-iterations");
            ++iteration_;
            emit(event(EventKind::IterationStarted));
            IterationRecord it;
            it.index = iteration_;
            it.problemText = state_.problemText(goal_, "tamp-" + std::to_string(iteration_), true);
            record_.iterations.push_back(it);

            PlanOptions po;
            po.optimal = options_.optimal;
            po.anytime = options_.anytime;
            po.anytimeSeconds = options_.anytimeSeconds;
            // One call is capped: a search that cannot find a plan explores the whole
            // (large) state space, while a new pose or forgotten block fact usually opens
            // a quick plan. A capped call counts as "no plan".
            const double cap =
                std::max(kPlannerCallSeconds, kPlannerCallShare * options_.timeoutSeconds);
            po.timeoutSeconds =
                options_.timeoutSeconds > 0 ? std::min(remaining(), cap) : kPlannerCallSeconds;
            po.cancel = options_.cancel;
            // Every goal item still to be placed on a support takes one of its free
            // positions (place consumes it, pick frees none): with fewer, no plan exists, and
            // the search would only find that out at its cap (seconds on a crowded table).
            // Sample more first (after the first round: that one's answer is quick anyway).
            PlanOutcome plan;
            if (noPlanRounds == 0 || !shortOfPlacePositions())
                plan = planner_.plan(domain_, current().problemText, po);
            else
                plan.solver = "count";
            record_.totals.solver += plan.seconds;
            current().planStatus = plan.status;
            current().solver = plan.solver;
            current().seconds = plan.seconds;
            current().evaluated = plan.evaluated;
            current().generated = plan.generated;
            current().groundActions = plan.groundActions;
            for (const auto& a : plan.plan)
                current().plan.push_back(a.toString());

            switch (plan.status) {
            case PlanStatus::Failed:
                return finish(SolveStatus::Failed,
                              "the task planner failed: " + plan.error.format(), plan.error.code);
            case PlanStatus::Cancelled: return finish(SolveStatus::Cancelled, "cancelled");
            case PlanStatus::Timeout:
                if (auto s = stopped()) return *s;
                [[fallthrough]];
            case PlanStatus::NoPlan: {
                Event e = event(EventKind::NoPlan);
                e.text = plan.solver;
                e.seconds = plan.seconds;
                e.evaluated = plan.evaluated;
                e.generated = plan.generated;
                e.reason = "no plan with the current poses";
                emit(std::move(e));
                if (options_.stopAfterIteration == iteration_)
                    return finish(SolveStatus::Stopped,
                                  "stopped after iteration " + std::to_string(iteration_));
                if (++noPlanRounds > options_.maxNoPlanRounds)
                    return finish(SolveStatus::GaveUp,
                                  "gave up after " + std::to_string(noPlanRounds) +
                                      " rounds of new poses without a plan" + culprits() +
                                      "; the limit is " + std::to_string(options_.maxNoPlanRounds) +
                                      " rounds, raise it with --max-no-plan-rounds");
                if (noPlanRounds >= 2 && !state_.blockFacts().empty()) {
                    // Block facts can chain into a cycle (A blocks B blocks C blocks A, each
                    // at other positions), which no new pose breaks: restart from the
                    // current state, as the thesis does for a double blocking.
                    Inference restart;
                    restart.clearBlocks = true;
                    restart.reason = "no plan while block facts hold: they may form a cycle";
                    learn(restart);
                    memory_.doubleBlocks = 0;
                    continue;
                }
                auto requests = inferFromNoPlan(state_, goal_, deadline_);
                auto names = sample(requests, true);
                if (names.empty()) {
                    if (auto s = stopped()) return *s;
                    return finish(SolveStatus::GaveUp,
                                  "gave up: the task planner found no plan and no new base pose "
                                  "or place position could be sampled" +
                                      culprits());
                }
                continue;
            }
            case PlanStatus::Solved: break;
            }
            noPlanRounds = 0;
            {
                Event e = event(EventKind::PlanFound);
                e.text = plan.solver;
                e.seconds = plan.seconds;
                e.evaluated = plan.evaluated;
                e.generated = plan.generated;
                e.plan = current().plan;
                emit(std::move(e));
            }
            if (options_.stopAfterIteration == iteration_)
                return finish(SolveStatus::Stopped,
                              "stopped after iteration " + std::to_string(iteration_));

            for (std::size_t i = 0; i < plan.plan.size(); ++i) {
                if (auto s = stopped()) return *s;
                auto inf = execute(plan.plan[i], static_cast<int>(i));
                if (!inf) {
                    ++current().executedActions;
                    if (replanAfterStep_) break;
                    continue;
                }
                if (inf->verdict == Verdict::Unsolvable || inf->verdict == Verdict::GaveUp) {
                    if (auto s = stopped()) return *s;
                    return finish(inf->verdict == Verdict::GaveUp ? SolveStatus::GaveUp
                                                                  : SolveStatus::Unsolvable,
                                  inf->reason);
                }
                learn(*inf);
                sample(inf->samples);
                break;
            }
        }
    }
};

} // namespace

SolveResult solve(Backend& backend, TaskPlanner& planner, const std::string& domainText,
                  const SolveOptions& options, const EventSink& sink) {
    SolveResult r = Loop(backend, planner, domainText, options, sink).run();
    r.record.metrics = computeMetrics(r.record, options.limits);
    return r;
}

} // namespace ts::tamp
