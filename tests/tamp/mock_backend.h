// SPDX-License-Identifier: Apache-2.0
#pragma once

// Test doubles for the loop: a backend whose executors fail as scripted, and a
// brute-force planner that reads the problem text back and searches breadth-first with
// SymbolicState::apply (so plans are shortest, and the printed problem is exercised).

#include <deque>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_set>
#include <vector>

#include "tamp/backend.h"
#include "tamp/task_planner.h"

namespace ts::tamp::test {

inline constexpr double kPi = 3.14159265358979323846;

struct ScriptedFailure {
    std::string action; ///< "pick", "place", "move_base", "move_arm"
    std::string item;   ///< for pick/place: which item; "" matches any
    ActionFailure failure;
    int times = 1;
};

class MockBackend : public Backend {
public:
    WorldSnapshot world;
    std::vector<ScriptedFailure> script;
    std::map<std::string, std::string> unreachable; ///< item → reason
    std::set<std::string> noRoom;                   ///< supports with no place to sample
    std::set<std::string> noBaseRoom;               ///< furniture with no base pose to sample
    std::vector<std::string> calls;
    std::function<void(const std::string&)> onCall;
    std::map<std::string, std::string> supportOf; ///< the geometric truth
    std::map<std::string, Vec3> positionOf;
    std::vector<Vec3> placeTargets;
    std::vector<PlaceRequest> placeRequests;
    std::map<std::string, double> yawOf;
    std::map<std::string, std::string> refusedPins; ///< item → reason
    std::map<std::string, double> placeSlip;        ///< item → x offset where it lands (m)
    std::map<std::string, double> yawSlip;          ///< item → yaw offset it lands with (rad)
    BasePose base;
    int placeSamples = 0;

    void addFurniture(const std::string& name, Vec3 at) {
        world.items.push_back({name, "", false, true, at, 0.0, {1.0, 0.8, 0.75}, 2 * kPi});
    }
    void addItem(const std::string& name, const std::string& on, Vec3 at) {
        world.items.push_back({name, on, true, false, at, 0.0, {0.05, 0.05, 0.1}, kPi / 2});
        supportOf[name] = on;
        positionOf[name] = at;
    }

    /// The world as the executors left it (moved items at their new places).
    WorldSnapshot snapshot() const override {
        WorldSnapshot w = world;
        w.base = base;
        for (auto& it : w.items) {
            if (auto p = positionOf.find(it.name); p != positionOf.end()) it.position = p->second;
            if (auto y = yawOf.find(it.name); y != yawOf.end()) it.yaw = y->second;
            if (auto s = supportOf.find(it.name); s != supportOf.end()) it.reference = s->second;
        }
        return w;
    }

    /// A pin lies at (x, y) from the support's centre, 0.45 m above it (as sampled spots).
    core::Result<ArmPosInfo> resolvePin(const std::string& item, const std::string& support,
                                        const world::GoalPin& pin) const override {
        if (auto r = refusedPins.find(item); r != refusedPins.end())
            return core::fail(core::badInput(r->second));
        for (const auto& it : world.items)
            if (it.name == support)
                return ArmPosInfo{
                    support,
                    {it.position.x + pin.x, it.position.y + pin.y, it.position.z + 0.45},
                    pin.yaw,
                    false,
                    item};
        return core::fail(core::badInput("no support " + support));
    }

    ActionOutcome pick(const PickRequest& r, const core::Deadline&) override {
        return act("pick", r.item, r.startTime, [&](ActionOutcome& o) {
            supportOf.erase(r.item);
            o.trajectory.attachments.push_back({r.startTime + 1.0, r.item, r.arm, {}, 0.0});
        });
    }
    ActionOutcome place(const PlaceRequest& r, const core::Deadline&) override {
        placeTargets.push_back(r.position);
        placeRequests.push_back(r);
        return act("place", r.item, r.startTime, [&](ActionOutcome& o) {
            supportOf[r.item] = r.reference;
            positionOf[r.item] = r.position;
            if (auto slip = placeSlip.find(r.item); slip != placeSlip.end())
                positionOf[r.item].x += slip->second;
            yawOf[r.item] = r.yaw + (yawSlip.contains(r.item) ? yawSlip.at(r.item) : 0.0);
            o.itemPosition = r.position;
            o.trajectory.attachments.push_back(
                {r.startTime + 1.0, r.item, r.reference, r.position, r.yaw});
        });
    }
    ActionOutcome moveBase(const MoveBaseRequest& r, const core::Deadline&) override {
        return act("move_base", "", r.startTime, [&](ActionOutcome& o) {
            o.trajectory.base.times = {r.startTime, r.startTime + 2.0};
            o.trajectory.base.poses = {base, r.target};
            base = r.target;
        });
    }
    ActionOutcome moveArm(const MoveArmRequest& r, const core::Deadline&) override {
        return act("move_arm", "", r.startTime, [](ActionOutcome&) {});
    }

    std::optional<BasePose> sampleBasePose(const std::string& furniture, core::Rng& rng) override {
        if (noBaseRoom.contains(furniture)) return std::nullopt;
        for (const auto& it : world.items)
            if (it.name == furniture)
                return BasePose{it.position.x - 1.0 + rng.normal(0, 0.1),
                                it.position.y + rng.normal(0, 0.1), 0.0};
        return std::nullopt;
    }
    std::optional<ArmPosInfo> samplePlacePosition(const std::string&, const std::string& support,
                                                  const std::vector<Vec3>& reserved,
                                                  core::Rng& rng) override {
        if (noRoom.contains(support)) return std::nullopt;
        for (const auto& it : world.items)
            if (it.name == support) {
                ++placeSamples;
                Vec3 p{it.position.x + rng.uniform(-0.4, 0.4),
                       it.position.y + rng.uniform(-0.3, 0.3), it.position.z + 0.45};
                for (const auto& r : reserved)
                    if (std::abs(r.x - p.x) < 1e-9 && std::abs(r.y - p.y) < 1e-9)
                        return std::nullopt;
                return ArmPosInfo{support, p, 0.0, true, ""};
            }
        return std::nullopt;
    }
    std::optional<std::string> provablyUnreachable(const std::string& item,
                                                   const std::string&) const override {
        auto it = unreachable.find(item);
        if (it == unreachable.end()) return std::nullopt;
        return it->second;
    }
    GoalCheck checkGoal(const std::vector<Atom>& goal) const override {
        for (const auto& g : goal) {
            if (g.predicate != "attached_to") continue;
            auto it = supportOf.find(g.args[0]);
            if (it == supportOf.end() || it->second != g.args[1])
                return {false, g.toString() + " does not hold in geometry"};
        }
        return {true, {}};
    }

private:
    ActionOutcome act(const std::string& action, const std::string& item, double t0,
                      const std::function<void(ActionOutcome&)>& onSuccess) {
        calls.push_back(action + (item.empty() ? "" : " " + item));
        if (onCall) onCall(calls.back());
        ActionOutcome o;
        for (auto& s : script) {
            if (s.times <= 0 || s.action != action) continue;
            if (!s.item.empty() && s.item != item) continue;
            --s.times;
            o.ok = false;
            o.failure = s.failure;
            o.times.ik = 0.01;
            return o;
        }
        o.ok = true;
        o.finalBase = base;
        o.trajectory.startTime = t0;
        o.trajectory.endTime = t0 + 2.0;
        o.trajectory.arm.jointNames = {"arm_1_joint", "arm_2_joint"};
        o.trajectory.arm.times = {t0, t0 + 2.0};
        o.trajectory.arm.points = {{0.0, 0.1}, {0.5, 0.6}};
        o.times = {0.01, 0.02, action == "move_base" ? 0.03 : 0.0};
        onSuccess(o);
        return o;
    }
};

/// Reads a problem printed by SymbolicState::problemText back into a state + goal.
inline bool readProblem(const std::string& text, SymbolicState& state, std::vector<Atom>& goal) {
    std::vector<std::string> tok;
    std::string cur;
    for (char c : text) {
        if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
            if (!cur.empty()) tok.push_back(cur);
            cur.clear();
            if (c != ' ' && c != '\n' && c != '\t') tok.emplace_back(1, c);
        } else {
            cur += c;
        }
    }
    auto find = [&](const std::string& key) {
        for (std::size_t i = 0; i < tok.size(); ++i)
            if (tok[i] == key) return i;
        return tok.size();
    };
    std::size_t i = find(":objects");
    if (i == tok.size()) return false;
    std::map<std::string, std::string> type;
    std::vector<std::string> pending, order;
    for (++i; i < tok.size() && tok[i] != ")"; ++i) {
        if (tok[i] == "-") {
            for (auto& n : pending)
                type[n] = tok[i + 1];
            pending.clear();
            ++i;
        } else {
            pending.push_back(tok[i]);
            order.push_back(tok[i]);
        }
    }
    auto readAtoms = [&](std::size_t from) {
        std::vector<Atom> atoms;
        int depth = 0;
        Atom a;
        bool negate = false;
        for (std::size_t k = from; k < tok.size(); ++k) {
            if (tok[k] == "(") {
                ++depth;
                if (tok[k + 1] == "not") {
                    negate = true;
                    ++k;
                } else if (tok[k + 1] != "and") {
                    a = Atom{tok[k + 1], {}, !negate};
                    ++k;
                    for (++k; tok[k] != ")"; ++k)
                        a.args.push_back(tok[k]);
                    atoms.push_back(a);
                    negate = false;
                    --depth;
                } else {
                    ++k;
                }
            } else if (tok[k] == ")") {
                if (--depth < 0) break;
            }
        }
        return atoms;
    };
    std::vector<Atom> init = readAtoms(find(":init"));
    goal = readAtoms(find(":goal"));
    std::set<std::string> supports, graspable;
    for (const auto& f : init) {
        if (f.predicate == "base_close_to" || f.predicate == "free_pos") supports.insert(f.args[0]);
        if (f.predicate == "attached_to" && type[f.args[1]] == "item") supports.insert(f.args[1]);
        if (f.predicate == "graspable") graspable.insert(f.args[0]);
    }
    for (const auto& n : order) {
        const std::string& t = type[n];
        if (t == "item")
            (void)state.addItem(n, graspable.contains(n), supports.contains(n));
        else if (t == "arm")
            (void)state.addArm(n);
        else if (t == "arm_pos")
            (void)state.addArmPos(n, {});
        else if (t == "base_pos")
            (void)state.addBasePos(n, {});
    }
    std::set<Atom> given(init.begin(), init.end());
    for (const auto& f : init)
        state.set(f, true);
    std::vector<std::string> bases = state.basePositions();
    bases.push_back(kIkBase);
    for (const auto& a : bases) {
        for (const auto& b : bases)
            if (!given.contains(Atom{"base_path", {a, b}})) state.set({"base_path", {a, b}}, false);
        for (const auto& s : state.supports())
            if (!given.contains(Atom{"base_close_to", {s, a}}))
                state.set({"base_close_to", {s, a}}, false);
    }
    return true;
}

class BruteForcePlanner : public TaskPlanner {
public:
    std::vector<std::string> problems;
    std::size_t maxNodes = 200000;

    PlanOutcome plan(const std::string&, const std::string& problemText,
                     const PlanOptions& options) override {
        problems.push_back(problemText);
        PlanOutcome out;
        out.solver = "BFS";
        if (options.cancel.cancelled()) {
            out.status = PlanStatus::Cancelled;
            return out;
        }
        SymbolicState start;
        std::vector<Atom> goal;
        if (!readProblem(problemText, start, goal)) {
            out.status = PlanStatus::Failed;
            out.error = core::badInput("unreadable problem");
            return out;
        }
        struct Node {
            SymbolicState state;
            std::vector<ActionCall> plan;
        };
        std::deque<Node> open;
        std::unordered_set<std::string> seen;
        auto key = [](const SymbolicState& s) {
            std::string k;
            for (const auto& f : s.trueFacts())
                k += f.toString();
            return k;
        };
        open.push_back({start, {}});
        seen.insert(key(start));
        while (!open.empty() && seen.size() < maxNodes) {
            Node n = std::move(open.front());
            open.pop_front();
            ++out.evaluated;
            if (n.state.goalHolds(goal)) {
                out.status = PlanStatus::Solved;
                out.plan = n.plan;
                return out;
            }
            for (const auto& call : successors(n.state)) {
                SymbolicState next = n.state;
                if (!next.apply(call)) continue;
                ++out.generated;
                if (!seen.insert(key(next)).second) continue;
                auto plan = n.plan;
                plan.push_back(call);
                open.push_back({std::move(next), std::move(plan)});
            }
        }
        out.status = PlanStatus::NoPlan;
        return out;
    }

private:
    static std::vector<ActionCall> successors(const SymbolicState& s) {
        std::vector<ActionCall> out;
        const std::string arm = s.arms().front();
        const std::string cap = s.currentArmPos(), cb = s.currentBase();
        std::string held;
        for (const auto& it : s.items())
            if (s.supportOf(it) == arm) held = it;
        if (held.empty()) {
            for (const auto& it : s.items())
                if (s.isGraspable(it) && !s.supportOf(it).empty() && !s.positionOf(it).empty())
                    out.push_back({"pick", {it, s.supportOf(it), arm, s.positionOf(it), cap, cb}});
        } else {
            for (const auto& sup : s.supports())
                for (const auto& p : s.freePositions(sup))
                    out.push_back({"place", {held, sup, arm, p, cap, cb}});
        }
        std::vector<std::string> bases = s.basePositions();
        bases.push_back(kIkBase);
        for (const auto& b : bases)
            if (b != cb) out.push_back({"move_base", {cb, b}});
        return out;
    }
};

} // namespace ts::tamp::test
