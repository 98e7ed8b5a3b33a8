// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the arm planner asks of the world: is a joint configuration valid, and if not, why.
// Implementations need not be thread-safe; one planner uses one checker from one thread.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "motion/joint_space.h"

namespace ts::motion {

/// The two bodies in contact ("arm_4_link", "shelf/board_2"); either may be an attached object.
struct CollidingPair {
    std::string first;
    std::string second;
    friend bool operator==(const CollidingPair&, const CollidingPair&) = default;
};

class StateValidity {
public:
    virtual ~StateValidity() = default;
    /// q has JointSpace::dimension() entries and lies within the limits.
    [[nodiscard]] virtual bool valid(std::span<const double> q) = 0;
    /// For an invalid q: the pair that makes it invalid, when the checker knows one.
    [[nodiscard]] virtual std::optional<CollidingPair> explain(std::span<const double> q) {
        (void)q;
        return std::nullopt;
    }
};

/// A checker from plain callables; `explain` is optional.
class FunctionValidity final : public StateValidity {
public:
    using ValidFn = std::function<bool(std::span<const double>)>;
    using ExplainFn = std::function<std::optional<CollidingPair>(std::span<const double>)>;

    explicit FunctionValidity(ValidFn valid, ExplainFn explain = {})
        : valid_(std::move(valid)), explain_(std::move(explain)) {}
    [[nodiscard]] bool valid(std::span<const double> q) override { return valid_(q); }
    [[nodiscard]] std::optional<CollidingPair> explain(std::span<const double> q) override {
        return explain_ ? explain_(q) : std::nullopt;
    }

private:
    ValidFn valid_;
    ExplainFn explain_;
};

/// Counts calls and checks straight joint-space motions at a fixed resolution. Both the
/// planner (through OMPL) and the post-processing go through this, so every accepted motion
/// was checked the same way.
class MotionChecker {
public:
    /// resolution: the largest per-joint step (rad or m) between two checked states.
    MotionChecker(const JointSpace& space, StateValidity& validity, double resolution);

    [[nodiscard]] bool stateValid(std::span<const double> q);
    /// Checks the interior and the end state of the straight segment a → b (not a itself).
    [[nodiscard]] bool motionValid(std::span<const double> a, std::span<const double> b);
    /// Every segment of a polyline, the first state included.
    [[nodiscard]] bool pathValid(std::span<const JointVector> path);

    [[nodiscard]] double resolution() const { return resolution_; }
    [[nodiscard]] std::uint64_t checks() const { return checks_; }
    [[nodiscard]] const JointSpace& space() const { return *space_; }
    [[nodiscard]] StateValidity& validity() { return *validity_; }

private:
    const JointSpace* space_;
    StateValidity* validity_;
    double resolution_;
    std::uint64_t checks_ = 0;
    JointVector scratch_;
    std::vector<int> order_; // motionValid's sample order (reused)
    std::vector<std::pair<int, int>> queue_;
};

} // namespace ts::motion
