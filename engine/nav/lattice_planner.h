// SPDX-License-Identifier: Apache-2.0
#pragma once

// State-lattice planning for the differential-drive base over (x, y, theta), as SBPL does
// (thesis 6.1.4; Pivtoraiko & Kelly 2005; Likhachev & Ferguson 2009): 16 headings, motion
// primitives forward (short and long), backward, turn in place, and forward and backward arcs
// to the neighbouring headings, each costed by its duration at the base's speed limits times a
// weight (straight motion preferred). Searched with ARA* (Likhachev, Gordon & Thrun 2003):
// weighted A* with a decreasing epsilon that re-uses g-values and the INCONS list between
// iterations, so each solution is at most epsilon times the optimal cost. The heuristic is
// the grid's navigation function (nav/grid_planner.h) divided by the top speed.

#include <vector>

#include "core/cancel.h"
#include "geometry/grid2d.h"
#include "nav/nav_types.h"
#include "nav/path_follower.h"

namespace ts::nav {

inline constexpr int kLatticeHeadings = 16;

struct LatticeOptions {
    BaseLimits limits; ///< speeds turn primitive lengths into durations
    double forwardWeight = 1.0;
    double arcWeight = 1.3;
    double backwardWeight = 2.0; ///< on top of the 5x slower reverse speed
    double turnWeight = 3.0;
    double initialEpsilon = 3.0;
    double epsilonStep = 0.5;         ///< epsilon decrease between ARA* iterations
    double startRecoveryRadius = 0.5; ///< m; see GridPathRequest
};

struct MotionPrimitive {
    int startHeading = 0;
    int endHeading = 0;
    int dx = 0; ///< end cell offset
    int dy = 0;
    Drive drive = Drive::Forward;
    double cost = 0;                   ///< weighted duration (s)
    std::vector<Pose2> poses;          ///< relative to the start cell centre, end last
    std::vector<geometry::Cell> swept; ///< cell offsets the base centre passes through
};

struct LatticeIteration {
    double epsilon = 0;
    double cost = 0; ///< weighted s
    double time = 0; ///< s since the search started
    std::size_t expansions = 0;
};

struct LatticePath {
    NavStatus status = NavStatus::NoPath;
    std::string message;
    std::vector<PathPoint> path;  ///< exact start, lattice poses, exact goal with its heading
    double cost = 0;              ///< weighted s of the best solution
    double epsilon = 0;           ///< its suboptimality bound
    double firstSolutionTime = 0; ///< s (heuristic field included)
    std::vector<LatticeIteration> iterations;
    std::size_t expansions = 0;
    bool startMoved = false;
    Pose2 start;
    double time = 0;

    [[nodiscard]] bool solved() const { return status == NavStatus::Solved; }
};

struct LatticeRequest {
    Pose2 start;
    Pose2 goal;
    double timeLimit = 1.0;         ///< s for the whole anytime search
    bool firstSolutionOnly = false; ///< stop after the first (epsilon-suboptimal) solution
    core::CancelToken cancel;
};

/// The planner keeps the grid by reference: it must outlive the planner.
class LatticePlanner {
public:
    explicit LatticePlanner(const geometry::Grid2D& grid, LatticeOptions options = {});

    [[nodiscard]] LatticePath plan(const LatticeRequest& request);

    [[nodiscard]] const std::vector<MotionPrimitive>& primitives(int heading) const {
        return primitives_[static_cast<std::size_t>(heading)];
    }
    /// Heading angle of a lattice heading index (the direction of its lattice vector).
    [[nodiscard]] static double headingAngle(int heading);
    /// Nearest lattice heading to an angle.
    [[nodiscard]] static int nearestHeading(double theta);

private:
    const geometry::Grid2D& grid_;
    LatticeOptions options_;
    std::vector<std::vector<MotionPrimitive>> primitives_;
};

} // namespace ts::nav
