// SPDX-License-Identifier: Apache-2.0
#pragma once

// Synthetic joint spaces for motion tests: axis-aligned box obstacles in joint space.

#include <string>
#include <vector>

#include "motion/state_validity.h"

namespace ts::motion::test {

struct JointBox {
    std::string name;
    JointVector lo;
    JointVector hi;
    [[nodiscard]] bool contains(std::span<const double> q, double padding = 0) const {
        for (std::size_t i = 0; i < q.size(); ++i)
            if (q[i] < lo[i] - padding || q[i] > hi[i] + padding) return false;
        return true;
    }
};

/// Boxes grown by `padding` on every side. Checking motions at resolution r can miss a
/// penetration of up to r / 2 per joint, so a planner given padding >= r never touches the
/// unpadded boxes: the tests re-check solutions densely against padding 0, the way the real
/// collision world is padded against the true geometry.
class BoxWorld final : public StateValidity {
public:
    std::vector<JointBox> boxes;
    double padding = 0;
    long calls = 0;

    [[nodiscard]] BoxWorld exact() const {
        BoxWorld w;
        w.boxes = boxes;
        return w;
    }

    [[nodiscard]] bool valid(std::span<const double> q) override {
        ++calls;
        for (const auto& b : boxes)
            if (b.contains(q, padding)) return false;
        return true;
    }
    [[nodiscard]] std::optional<CollidingPair> explain(std::span<const double> q) override {
        for (const auto& b : boxes)
            if (b.contains(q, padding)) return CollidingPair{"arm", b.name};
        return std::nullopt;
    }
};

inline JointSpace unitSpace(std::size_t dim, double velocity = 1.0) {
    JointSpace s;
    for (std::size_t i = 0; i < dim; ++i) {
        s.names.push_back("j" + std::to_string(i));
        s.lower.push_back(-1.0);
        s.upper.push_back(1.0);
        s.maxVelocity.push_back(velocity * (1.0 + 0.25 * static_cast<double>(i)));
    }
    return s;
}

/// A wall across the first joint at [-0.1, 0.1] with a gap: the other joints must be in
/// the gap [gapLo, gapHi] (on joint 1) to pass.
inline JointBox wallBelow(std::size_t dim, double gapLo) {
    JointBox b{"wall_low", JointVector(dim, -2.0), JointVector(dim, 2.0)};
    b.lo[0] = -0.1;
    b.hi[0] = 0.1;
    b.hi[1] = gapLo;
    return b;
}
inline JointBox wallAbove(std::size_t dim, double gapHi) {
    JointBox b{"wall_high", JointVector(dim, -2.0), JointVector(dim, 2.0)};
    b.lo[0] = -0.1;
    b.hi[0] = 0.1;
    b.lo[1] = gapHi;
    return b;
}

} // namespace ts::motion::test
