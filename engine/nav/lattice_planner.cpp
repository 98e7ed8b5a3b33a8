// SPDX-License-Identifier: Apache-2.0
#include "nav/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "core/stopwatch.h"
#include "nav/grid_planner.h"

namespace ts::nav {
namespace {

using geometry::Cell;

// Integer lattice vectors of the 16 headings, SBPL-style (22.5 deg steps approximated by
// small integer directions so straight motions end exactly on cell centres).
constexpr int kVec[kLatticeHeadings][2] = {{1, 0},  {2, 1},  {1, 1},  {1, 2},   {0, 1},   {-1, 2},
                                           {-1, 1}, {-2, 1}, {-1, 0}, {-2, -1}, {-1, -1}, {-1, -2},
                                           {0, -1}, {1, -2}, {1, -1}, {2, -1}};

// The octile navigation function overestimates Euclidean distance by at most this factor;
// dividing by it keeps the heuristic admissible for the continuous primitives.
constexpr double kOctileOverEuclid = 1.0824;

int wrapHeading(int h) {
    return ((h % kLatticeHeadings) + kLatticeHeadings) % kLatticeHeadings;
}

// Cells (offsets from the start cell) visited by dense samples of a curve in cell units,
// where (0, 0) is the start cell centre.
void addSwept(std::vector<Cell>& swept, double x, double y) {
    const Cell c{static_cast<int>(std::floor(x + 0.5)), static_cast<int>(std::floor(y + 0.5))};
    if (std::find(swept.begin(), swept.end(), c) == swept.end()) swept.push_back(c);
}

MotionPrimitive straight(int k, int steps, bool forward, const LatticeOptions& o, double res) {
    MotionPrimitive p;
    p.startHeading = p.endHeading = k;
    const int sign = forward ? 1 : -1;
    p.dx = sign * steps * kVec[k][0];
    p.dy = sign * steps * kVec[k][1];
    p.drive = forward ? Drive::Forward : Drive::Backward;
    const double theta = LatticePlanner::headingAngle(k);
    const double lenCells = std::hypot(p.dx, p.dy);
    const int n = std::max(1, static_cast<int>(std::ceil(lenCells * 20)));
    for (int i = 0; i <= n; ++i) {
        const double s = static_cast<double>(i) / n;
        addSwept(p.swept, s * p.dx, s * p.dy);
    }
    const int posesN = std::max(1, static_cast<int>(std::ceil(lenCells / 2)));
    for (int i = 1; i <= posesN; ++i) {
        const double s = static_cast<double>(i) / posesN;
        p.poses.push_back({s * p.dx * res, s * p.dy * res, theta});
    }
    const double len = lenCells * res;
    p.cost = forward ? len / o.limits.maxForward * o.forwardWeight
                     : len / o.limits.maxReverse * o.backwardWeight;
    return p;
}

MotionPrimitive turn(int k, int dir, const LatticeOptions& o) {
    MotionPrimitive p;
    p.startHeading = k;
    p.endHeading = wrapHeading(k + dir);
    p.drive = Drive::TurnInPlace;
    const double delta =
        wrapAngle(LatticePlanner::headingAngle(p.endHeading) - LatticePlanner::headingAngle(k));
    p.poses.push_back({0, 0, LatticePlanner::headingAngle(p.endHeading)});
    p.swept.push_back({0, 0});
    p.cost = std::abs(delta) / o.limits.maxYawRate * o.turnWeight;
    return p;
}

// A forward arc to the neighbouring heading: a cubic Hermite curve whose end tangents follow
// the two headings, ending on the cell whose chord direction best matches a circular arc.
MotionPrimitive arc(int k, int dir, const LatticeOptions& o, double res) {
    MotionPrimitive p;
    p.startHeading = k;
    p.endHeading = wrapHeading(k + dir);
    p.drive = Drive::Forward;
    const double t0 = LatticePlanner::headingAngle(k);
    const double delta = wrapAngle(LatticePlanner::headingAngle(p.endHeading) - t0);
    const double t1 = t0 + delta;
    const double chordDir = t0 + 0.5 * delta;
    double bestErr = std::numeric_limits<double>::infinity();
    for (double L = 5.0; L <= 10.0; L += 0.5) {
        const int ex = static_cast<int>(std::lround(L * std::cos(chordDir)));
        const int ey = static_cast<int>(std::lround(L * std::sin(chordDir)));
        const double err = std::abs(wrapAngle(std::atan2(ey, ex) - chordDir));
        if (err < bestErr - 1e-9) {
            bestErr = err;
            p.dx = ex;
            p.dy = ey;
        }
    }
    const double chord = std::hypot(p.dx, p.dy);
    const double m0x = chord * std::cos(t0), m0y = chord * std::sin(t0);
    const double m1x = chord * std::cos(t1), m1y = chord * std::sin(t1);
    const auto point = [&](double s, double& x, double& y, double& th) {
        const double s2 = s * s, s3 = s2 * s;
        const double h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
        x = h10 * m0x + h01 * p.dx + h11 * m1x;
        y = h10 * m0y + h01 * p.dy + h11 * m1y;
        const double d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
        th = std::atan2(d10 * m0y + d01 * p.dy + d11 * m1y, d10 * m0x + d01 * p.dx + d11 * m1x);
    };
    const int n = std::max(1, static_cast<int>(std::ceil(chord * 40)));
    double length = 0, px = 0, py = 0;
    for (int i = 0; i <= n; ++i) {
        double x, y, th;
        point(static_cast<double>(i) / n, x, y, th);
        addSwept(p.swept, x, y);
        length += std::hypot(x - px, y - py);
        px = x;
        py = y;
    }
    const int posesN = 8;
    for (int i = 1; i <= posesN; ++i) {
        double x, y, th;
        point(static_cast<double>(i) / posesN, x, y, th);
        p.poses.push_back({x * res, y * res, i == posesN ? t1 : th});
    }
    p.cost = std::max(length * res / o.limits.maxForward, std::abs(delta) / o.limits.maxYawRate) *
             o.arcWeight;
    return p;
}

// A backward arc: a forward arc ending at heading k, driven in reverse from its end. The base
// keeps facing along the curve's tangent, so its heading turns from k back by one step.
MotionPrimitive backArc(int k, int dir, const LatticeOptions& o, double res) {
    const MotionPrimitive f = arc(wrapHeading(k - dir), dir, o, res);
    MotionPrimitive p;
    p.startHeading = k;
    p.endHeading = f.startHeading;
    p.dx = -f.dx;
    p.dy = -f.dy;
    p.drive = Drive::Backward;
    for (const Cell& c : f.swept)
        p.swept.push_back({c.x - f.dx, c.y - f.dy});
    std::vector<Pose2> along{{0, 0, LatticePlanner::headingAngle(f.startHeading)}};
    along.insert(along.end(), f.poses.begin(), f.poses.end());
    double length = 0;
    for (std::size_t i = along.size() - 1; i-- > 0;) {
        const Pose2& q = along[i];
        const Pose2& prev = along[i + 1];
        length += std::hypot(q.x - prev.x, q.y - prev.y);
        p.poses.push_back({q.x - f.dx * res, q.y - f.dy * res, q.theta});
    }
    const double delta = std::abs(
        wrapAngle(LatticePlanner::headingAngle(p.endHeading) - LatticePlanner::headingAngle(k)));
    p.cost = std::max(length / o.limits.maxReverse, delta / o.limits.maxYawRate) * o.backwardWeight;
    return p;
}

struct HeapItem {
    double f;
    double g;
    std::int32_t slot;
    bool operator>(const HeapItem& o) const {
        return f > o.f || (f == o.f && (g < o.g || (g == o.g && slot > o.slot)));
    }
};

} // namespace

double LatticePlanner::headingAngle(int heading) {
    const int h = wrapHeading(heading);
    return std::atan2(static_cast<double>(kVec[h][1]), static_cast<double>(kVec[h][0]));
}

int LatticePlanner::nearestHeading(double theta) {
    int best = 0;
    double bestErr = std::numeric_limits<double>::infinity();
    for (int h = 0; h < kLatticeHeadings; ++h) {
        const double e = std::abs(wrapAngle(theta - headingAngle(h)));
        if (e < bestErr) {
            bestErr = e;
            best = h;
        }
    }
    return best;
}

LatticePlanner::LatticePlanner(const geometry::Grid2D& grid, LatticeOptions options)
    : grid_(grid), options_(options), primitives_(kLatticeHeadings) {
    const double res = grid.resolution > 0 ? grid.resolution : 0.05;
    for (int k = 0; k < kLatticeHeadings; ++k) {
        auto& list = primitives_[static_cast<std::size_t>(k)];
        const double vecLen = std::hypot(kVec[k][0], kVec[k][1]);
        list.push_back(straight(k, 1, true, options_, res));
        list.push_back(straight(k, std::max(2, static_cast<int>(std::lround(8.0 / vecLen))), true,
                                options_, res));
        list.push_back(straight(k, 1, false, options_, res));
        list.push_back(turn(k, 1, options_));
        list.push_back(turn(k, -1, options_));
        list.push_back(arc(k, 1, options_, res));
        list.push_back(arc(k, -1, options_, res));
        list.push_back(backArc(k, 1, options_, res));
        list.push_back(backArc(k, -1, options_, res));
    }
}

LatticePath LatticePlanner::plan(const LatticeRequest& request) {
    core::Stopwatch clock;
    LatticePath out;
    out.start = request.start;
    const auto done = [&](NavStatus s, std::string msg) {
        out.status = s;
        out.message = std::move(msg);
        out.time = clock.seconds();
        return out;
    };
    if (!(options_.initialEpsilon >= 1) || !(options_.epsilonStep > 0))
        return done(NavStatus::BadRequest, "ARA* needs initialEpsilon >= 1 and epsilonStep > 0");

    const geometry::Grid2D& grid = grid_;
    const auto ends =
        resolveEndpoints(grid, request.start, request.goal, options_.startRecoveryRadius);
    if (!ends) return done(ends.error().status, ends.error().message);
    const Cell start = ends->start;
    const Cell goal = ends->goal;
    out.start = ends->startPose;
    out.startMoved = ends->startMoved;
    std::string note = ends->note;

    const core::Deadline deadline(request.timeLimit, request.cancel);
    // Heuristic: cost-to-go of the 2-D navigation function at top speed and lowest weight.
    const std::vector<float> field = navigationFunction(grid, goal);
    const double minWeight = std::min(options_.forwardWeight, options_.arcWeight);
    const double hScale = minWeight / options_.limits.maxForward / kOctileOverEuclid;
    if (!std::isfinite(field[grid.index(start)]))
        return done(NavStatus::NoPath, "the goal is not reachable from the start on the grid");

    const int H = kLatticeHeadings;
    const std::size_t cells =
        static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
    std::vector<std::int32_t> slotOf(cells * H, -1);
    struct State {
        std::int32_t cell;
        std::int8_t heading;
        double g;
        double h;
        std::int32_t parent;
        std::int16_t prim;
        std::int32_t closedIter;
        bool inOpen;
        bool incons;
    };
    std::vector<State> states;
    states.reserve(1 << 16);
    const auto stateFor = [&](Cell c, int heading) -> std::int32_t {
        const std::size_t key = grid.index(c) * H + static_cast<std::size_t>(heading);
        std::int32_t& s = slotOf[key];
        if (s < 0) {
            s = static_cast<std::int32_t>(states.size());
            states.push_back({static_cast<std::int32_t>(grid.index(c)),
                              static_cast<std::int8_t>(heading),
                              std::numeric_limits<double>::infinity(),
                              field[grid.index(c)] * hScale, -1, -1, 0, false, false});
        }
        return s;
    };
    const int startHeading = nearestHeading(out.start.theta);
    const int goalHeading = nearestHeading(request.goal.theta);
    const std::int32_t startSlot = stateFor(start, startHeading);
    const std::int32_t goalSlot = stateFor(goal, goalHeading);
    states[static_cast<std::size_t>(startSlot)].g = 0;

    std::vector<HeapItem> heap;
    std::vector<std::int32_t> incons;
    double eps = options_.initialEpsilon;
    int iter = 1;
    const auto push = [&](std::int32_t s) {
        State& st = states[static_cast<std::size_t>(s)];
        st.inOpen = true;
        heap.push_back({st.g + eps * st.h, st.g, s});
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
    };
    push(startSlot);

    bool interrupted = false;
    const auto improvePath = [&] {
        while (!heap.empty()) {
            const double goalF = states[static_cast<std::size_t>(goalSlot)].g;
            if (heap.front().f >= goalF) break;
            if ((out.expansions & 255) == 0 && deadline.stop()) {
                interrupted = true;
                return;
            }
            std::pop_heap(heap.begin(), heap.end(), std::greater<>());
            const HeapItem item = heap.back();
            heap.pop_back();
            State& st = states[static_cast<std::size_t>(item.slot)];
            if (!st.inOpen || item.g != st.g) continue; // stale entry
            st.inOpen = false;
            st.closedIter = iter;
            ++out.expansions;
            const Cell c{static_cast<int>(st.cell % grid.width),
                         static_cast<int>(st.cell / grid.width)};
            const double g = st.g;
            const auto& prims = primitives_[static_cast<std::size_t>(st.heading)];
            for (std::size_t pi = 0; pi < prims.size(); ++pi) {
                const MotionPrimitive& p = prims[pi];
                bool free = true;
                for (const Cell& o : p.swept)
                    if (grid.blocked({c.x + o.x, c.y + o.y})) {
                        free = false;
                        break;
                    }
                if (!free) continue;
                const Cell nc{c.x + p.dx, c.y + p.dy};
                if (!std::isfinite(field[grid.index(nc)])) continue;
                const std::int32_t ns = stateFor(nc, p.endHeading);
                State& nst = states[static_cast<std::size_t>(ns)]; // after stateFor: stable
                const double ng = g + p.cost;
                if (ng < nst.g) {
                    nst.g = ng;
                    nst.parent = item.slot;
                    nst.prim = static_cast<std::int16_t>(pi);
                    if (nst.closedIter == iter) {
                        if (!nst.incons) {
                            nst.incons = true;
                            incons.push_back(ns);
                        }
                    } else {
                        push(ns);
                    }
                }
            }
        }
    };

    // Reads back the current solution into out.path.
    const auto extract = [&] {
        std::vector<std::int32_t> chain;
        for (std::int32_t s = goalSlot; s >= 0; s = states[static_cast<std::size_t>(s)].parent)
            chain.push_back(s);
        std::reverse(chain.begin(), chain.end());
        out.path.clear();
        out.path.push_back({request.start, Drive::Forward});
        const Pose2 centre{grid.centreX(start), grid.centreY(start), request.start.theta};
        if (out.startMoved ||
            std::hypot(centre.x - request.start.x, centre.y - request.start.y) > 1e-9)
            out.path.push_back({centre, Drive::Forward});
        out.path.push_back({{centre.x, centre.y, headingAngle(startHeading)}, Drive::TurnInPlace});
        for (std::size_t i = 1; i < chain.size(); ++i) {
            const State& from = states[static_cast<std::size_t>(chain[i - 1])];
            const State& to = states[static_cast<std::size_t>(chain[i])];
            const MotionPrimitive& p = primitives_[static_cast<std::size_t>(from.heading)]
                                                  [static_cast<std::size_t>(to.prim)];
            const Cell fc{static_cast<int>(from.cell % grid.width),
                          static_cast<int>(from.cell / grid.width)};
            const double ox = grid.centreX(fc), oy = grid.centreY(fc);
            for (const Pose2& q : p.poses)
                out.path.push_back({{ox + q.x, oy + q.y, q.theta}, p.drive});
        }
        const Pose2 gc{grid.centreX(goal), grid.centreY(goal), headingAngle(goalHeading)};
        if (std::hypot(gc.x - request.goal.x, gc.y - request.goal.y) > 1e-9)
            out.path.push_back({{request.goal.x, request.goal.y, gc.theta}, Drive::Forward});
        out.path.push_back({request.goal, Drive::TurnInPlace});
        out.cost = states[static_cast<std::size_t>(goalSlot)].g;
        out.epsilon = eps;
        out.iterations.push_back({eps, out.cost, clock.seconds(), out.expansions});
        if (out.iterations.size() == 1) out.firstSolutionTime = clock.seconds();
    };

    for (;;) {
        improvePath();
        const bool haveSolution = std::isfinite(states[static_cast<std::size_t>(goalSlot)].g);
        if (!interrupted && haveSolution) extract();
        if (interrupted || !haveSolution || request.firstSolutionOnly || eps <= 1.0) break;
        eps = std::max(1.0, eps - options_.epsilonStep);
        ++iter;
        // OPEN := OPEN u INCONS, re-keyed with the new epsilon; CLOSED := {} by the new iter.
        std::vector<std::int32_t> open;
        for (const HeapItem& it : heap) {
            State& st = states[static_cast<std::size_t>(it.slot)];
            if (st.inOpen && it.g == st.g) {
                open.push_back(it.slot);
                st.inOpen = false; // de-duplicates the heap's stale copies
            }
        }
        for (std::int32_t s : incons) {
            states[static_cast<std::size_t>(s)].incons = false;
            if (!states[static_cast<std::size_t>(s)].inOpen) open.push_back(s);
        }
        incons.clear();
        heap.clear();
        for (std::int32_t s : open)
            if (!states[static_cast<std::size_t>(s)].inOpen) push(s);
    }
    out.time = clock.seconds();
    if (!out.iterations.empty()) {
        out.status = NavStatus::Solved;
        out.message = note.empty() ? "solved" : note;
        return out;
    }
    if (interrupted)
        return done(deadline.cancelled() ? NavStatus::Cancelled : NavStatus::Timeout,
                    deadline.cancelled() ? "cancelled" : "no lattice path within the time limit");
    return done(NavStatus::NoPath, "no collision-free lattice path from start to goal");
}

} // namespace ts::nav
