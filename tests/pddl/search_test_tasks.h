// SPDX-License-Identifier: Apache-2.0
#pragma once

// Hand-built ground tasks for the search and heuristic tests, and an independent plan
// simulator (std::set semantics, written from task.h's definition) to validate plans.

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/rng.h"
#include "pddl/task.h"

namespace ts::pddl::testing {

class TaskBuilder {
public:
    FactId fact(const std::string& name) {
        auto [it, fresh] = ids_.try_emplace(name, FactId(task_.facts.size()));
        if (fresh) task_.facts.push_back(name);
        return it->second;
    }
    GroundAction& action(const std::string& name, std::vector<FactId> pre, std::vector<FactId> add,
                         std::vector<FactId> del, std::int64_t cost = 1) {
        GroundAction a;
        a.name = name;
        a.pre = std::move(pre);
        a.add = std::move(add);
        a.del = std::move(del);
        a.cost = cost;
        task_.actions.push_back(std::move(a));
        return task_.actions.back();
    }
    void init(FactId f) { task_.init.push_back(f); }
    void goal(FactId f) { task_.goal.push_back(f); }
    void goalClause(std::vector<FactId> c) { task_.goalClauses.push_back(std::move(c)); }
    void costs(bool actionCosts) { task_.unitCost = !actionCosts; }

    GroundTask build() {
        GroundTask t = task_;
        auto norm = [](std::vector<FactId>& v) {
            std::sort(v.begin(), v.end());
            v.erase(std::unique(v.begin(), v.end()), v.end());
        };
        for (auto& a : t.actions) {
            norm(a.pre);
            norm(a.add);
            norm(a.del);
            for (auto& c : a.clauses)
                norm(c);
            for (auto& e : a.effects) {
                norm(e.condition);
                norm(e.add);
                norm(e.del);
            }
        }
        norm(t.init);
        norm(t.goal);
        for (auto& c : t.goalClauses)
            norm(c);
        t.stats.actions = t.actions.size();
        t.stats.facts = t.facts.size();
        return t;
    }

private:
    GroundTask task_;
    std::map<std::string, FactId> ids_;
};

/// Simulates the plan; returns "" when it is applicable and reaches the goal, else why not.
inline std::string simulate(const GroundTask& task, const std::vector<ActionId>& plan,
                            std::int64_t* cost = nullptr) {
    std::set<FactId> s(task.init.begin(), task.init.end());
    std::int64_t c = 0;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        if (plan[i] < 0 || std::size_t(plan[i]) >= task.actions.size())
            return "step " + std::to_string(i) + ": no such action";
        const GroundAction& a = task.actions[std::size_t(plan[i])];
        for (FactId f : a.pre)
            if (!s.count(f)) return "step " + std::to_string(i) + " " + a.name + ": precondition";
        for (const auto& clause : a.clauses)
            if (std::none_of(clause.begin(), clause.end(), [&](FactId f) { return s.count(f); }))
                return "step " + std::to_string(i) + " " + a.name + ": clause";
        std::set<FactId> del(a.del.begin(), a.del.end()), add(a.add.begin(), a.add.end());
        for (const auto& e : a.effects)
            if (std::all_of(e.condition.begin(), e.condition.end(),
                            [&](FactId f) { return s.count(f) > 0; })) {
                del.insert(e.del.begin(), e.del.end());
                add.insert(e.add.begin(), e.add.end());
            }
        for (FactId f : del)
            s.erase(f);
        for (FactId f : add)
            s.insert(f);
        c += task.unitCost ? 1 : a.cost;
    }
    for (FactId f : task.goal)
        if (!s.count(f)) return "goal " + task.facts[std::size_t(f)] + " not reached";
    for (const auto& clause : task.goalClauses)
        if (std::none_of(clause.begin(), clause.end(), [&](FactId f) { return s.count(f); }))
            return "goal clause not reached";
    if (cost) *cost = c;
    return "";
}

/// Gripper: `balls` balls in room a, a robot with two grippers, goal all balls in room b.
/// Optimal length for an even count n: 3n - 1.
inline GroundTask gripper(int balls) {
    TaskBuilder b;
    const char* rooms[] = {"a", "b"};
    const char* hands[] = {"left", "right"};
    for (const char* r : rooms)
        b.fact(std::string("(at-robby ") + r + ")");
    for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y)
            if (x != y)
                b.action(std::string("(move ") + rooms[x] + " " + rooms[y] + ")",
                         {b.fact(std::string("(at-robby ") + rooms[x] + ")")},
                         {b.fact(std::string("(at-robby ") + rooms[y] + ")")},
                         {b.fact(std::string("(at-robby ") + rooms[x] + ")")});
    for (int i = 0; i < balls; ++i) {
        std::string ball = "ball" + std::to_string(i);
        for (const char* r : rooms)
            for (const char* h : hands) {
                FactId at = b.fact("(at " + ball + " " + r + ")");
                FactId robby = b.fact(std::string("(at-robby ") + r + ")");
                FactId free = b.fact(std::string("(free ") + h + ")");
                FactId carry = b.fact("(carry " + ball + " " + h + ")");
                b.action("(pick " + ball + " " + r + " " + h + ")", {at, robby, free}, {carry},
                         {at, free});
                b.action("(drop " + ball + " " + r + " " + h + ")", {carry, robby}, {at, free},
                         {carry});
            }
        b.init(b.fact("(at " + ball + " a)"));
        b.goal(b.fact("(at " + ball + " b)"));
    }
    b.init(b.fact("(at-robby a)"));
    b.init(b.fact("(free left)"));
    b.init(b.fact("(free right)"));
    return b.build();
}

/// Towers of Hanoi with `disks` disks on three pegs (optimal length 2^n - 1).
inline GroundTask hanoi(int disks) {
    TaskBuilder b;
    // Places: pegs p0..p2 and disks d0 (smallest) .. d(n-1).
    std::vector<std::string> places = {"p0", "p1", "p2"};
    for (int d = 0; d < disks; ++d)
        places.push_back("d" + std::to_string(d));
    auto size = [&](const std::string& p) { return p[0] == 'p' ? 1000 : std::stoi(p.substr(1)); };
    auto clear = [&](const std::string& p) { return b.fact("(clear " + p + ")"); };
    auto on = [&](const std::string& d, const std::string& p) {
        return b.fact("(on " + d + " " + p + ")");
    };
    for (int d = 0; d < disks; ++d) {
        std::string disk = "d" + std::to_string(d);
        for (const auto& from : places)
            for (const auto& to : places) {
                if (from == to || from == disk || to == disk) continue;
                if (size(from) <= d || size(to) <= d) continue;
                b.action("(move " + disk + " " + from + " " + to + ")",
                         {on(disk, from), clear(disk), clear(to)}, {on(disk, to), clear(from)},
                         {on(disk, from), clear(to)});
            }
    }
    // Initially all on p0, largest at the bottom; goal: all on p2.
    for (int d = 0; d < disks; ++d) {
        std::string below = d + 1 < disks ? "d" + std::to_string(d + 1) : "p0";
        std::string belowGoal = d + 1 < disks ? "d" + std::to_string(d + 1) : "p2";
        b.init(on("d" + std::to_string(d), below));
        b.goal(on("d" + std::to_string(d), belowGoal));
    }
    b.init(clear("d0"));
    b.init(clear("p1"));
    b.init(clear("p2"));
    return b.build();
}

/// A w x h grid with per-cell entry costs (1 + (x*7 + y*3) % 5); start (0,0), goal corner.
/// Cells with (x + 2y) % 7 == 3 are walls.
inline GroundTask weightedGrid(int w, int h, std::int64_t* optimal = nullptr) {
    TaskBuilder b;
    auto cell = [&](int x, int y) {
        return b.fact("(at c" + std::to_string(x) + "-" + std::to_string(y) + ")");
    };
    auto wall = [](int x, int y) { return (x + 2 * y) % 7 == 3 && !(x == 0 && y == 0); };
    auto cost = [](int x, int y) { return std::int64_t(1 + (x * 7 + y * 3) % 5); };
    for (int x = 0; x < w; ++x)
        for (int y = 0; y < h; ++y)
            cell(x, y);
    const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
    for (int x = 0; x < w; ++x)
        for (int y = 0; y < h; ++y)
            for (int k = 0; k < 4; ++k) {
                int nx = x + dx[k], ny = y + dy[k];
                if (nx < 0 || ny < 0 || nx >= w || ny >= h || wall(x, y) || wall(nx, ny)) continue;
                b.action("(step c" + std::to_string(x) + "-" + std::to_string(y) + " c" +
                             std::to_string(nx) + "-" + std::to_string(ny) + ")",
                         {cell(x, y)}, {cell(nx, ny)}, {cell(x, y)}, cost(nx, ny));
            }
    b.init(cell(0, 0));
    int gx = w - 1, gy = h - 1;
    while (wall(gx, gy))
        --gx;
    b.goal(cell(gx, gy));
    b.costs(true);
    if (optimal) {
        // Dijkstra on the grid itself (a cross-check independent of the planner).
        std::vector<std::int64_t> dist(std::size_t(w * h), -1);
        std::set<std::pair<std::int64_t, int>> q{{0, 0}};
        std::vector<std::int64_t> best(std::size_t(w * h), 1 << 30);
        best[0] = 0;
        while (!q.empty()) {
            auto [d, i] = *q.begin();
            q.erase(q.begin());
            if (dist[std::size_t(i)] >= 0) continue;
            dist[std::size_t(i)] = d;
            int x = i / h, y = i % h;
            for (int k = 0; k < 4; ++k) {
                int nx = x + dx[k], ny = y + dy[k];
                if (nx < 0 || ny < 0 || nx >= w || ny >= h || wall(nx, ny)) continue;
                int j = nx * h + ny;
                std::int64_t nd = d + cost(nx, ny);
                if (nd < best[std::size_t(j)]) {
                    best[std::size_t(j)] = nd;
                    q.insert({nd, j});
                }
            }
        }
        *optimal = dist[std::size_t(gx * h + gy)];
    }
    return b.build();
}

/// Relaxed-solvable but unsolvable: a and b exclude each other, the goal needs both.
/// `padding` independent switches blow up the state space (2^padding states).
inline GroundTask exclusiveToggles(int padding) {
    TaskBuilder b;
    FactId a = b.fact("(a)"), na = b.fact("(not-a)"), bb = b.fact("(b)");
    b.action("(set-a)", {}, {a}, {bb, na});
    b.action("(set-b)", {}, {bb}, {a});
    b.action("(clear-a)", {a}, {na}, {a});
    for (int i = 0; i < padding; ++i) {
        FactId on = b.fact("(on s" + std::to_string(i) + ")");
        FactId off = b.fact("(off s" + std::to_string(i) + ")");
        b.action("(switch-on s" + std::to_string(i) + ")", {off}, {on}, {off});
        b.action("(switch-off s" + std::to_string(i) + ")", {on}, {off}, {on});
        b.init(off);
    }
    b.init(na);
    b.goal(a);
    b.goal(bb);
    return b.build();
}

/// Switches with a goal needing all on and one fact that is never added (padding gives a
/// large state space for limit tests: relaxed-unreachable goals are rejected at once, so the
/// unreachable part is hidden behind a clause that the relaxation can satisfy).
inline GroundTask bigCounter(int bits) {
    TaskBuilder b;
    for (int i = 0; i < bits; ++i) {
        FactId on = b.fact("(on s" + std::to_string(i) + ")");
        FactId off = b.fact("(off s" + std::to_string(i) + ")");
        b.action("(switch-on s" + std::to_string(i) + ")", {off}, {on}, {off});
        b.action("(switch-off s" + std::to_string(i) + ")", {on}, {off}, {on});
        b.init(off);
        b.goal(on);
    }
    // The goal also needs (done), reachable only when all switches are on and off at once.
    FactId done = b.fact("(done)");
    std::vector<FactId> pre;
    for (int i = 0; i < bits; ++i) {
        pre.push_back(b.fact("(on s" + std::to_string(i) + ")"));
        pre.push_back(b.fact("(off s" + std::to_string(i) + ")"));
    }
    b.action("(finish)", pre, {done}, {});
    b.goal(done);
    return b.build();
}

/// A random task (seeded): `facts` facts, `actions` actions with up to 3 preconditions, a
/// clause now and then, conditional effects, and costs 0..4.
inline GroundTask randomTask(core::Rng& rng, int facts, int actions) {
    TaskBuilder b;
    for (int f = 0; f < facts; ++f)
        b.fact("(f" + std::to_string(f) + ")");
    auto pick = [&](int n) {
        std::vector<FactId> v;
        for (int i = 0; i < n; ++i)
            v.push_back(FactId(rng.below(std::uint64_t(facts))));
        return v;
    };
    for (int a = 0; a < actions; ++a) {
        GroundAction& act = b.action("(a" + std::to_string(a) + ")", pick(int(rng.below(3))),
                                     pick(1 + int(rng.below(2))), pick(int(rng.below(3))),
                                     std::int64_t(rng.below(5)));
        if (rng.below(4) == 0) act.clauses.push_back(pick(2));
        if (rng.below(3) == 0) {
            ConditionalEffect e;
            e.condition = pick(1);
            e.add = pick(1);
            e.del = pick(int(rng.below(2)));
            act.effects.push_back(e);
        }
    }
    for (FactId f : pick(2))
        b.init(f);
    for (FactId f : pick(2 + int(rng.below(2))))
        b.goal(f);
    if (rng.below(4) == 0) b.goalClause(pick(2));
    b.costs(true);
    return b.build();
}

} // namespace ts::pddl::testing
