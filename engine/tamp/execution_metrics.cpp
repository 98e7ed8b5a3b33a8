// SPDX-License-Identifier: Apache-2.0
#include "tamp/execution_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tamp/execution_record.h"

namespace ts::tamp {
namespace {

// Below this a base trajectory did not move the base (its samples repeat the pose).
constexpr double kStill = 1e-4; // m and rad

double yawChange(double from, double to) {
    return std::abs(std::remainder(to - from, 2.0 * std::numbers::pi));
}

double number(const core::Json& j, const char* key) {
    if (!j.is_object()) return 0.0;
    auto it = j.find(key);
    return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

/// The arm's configuration held at `t` by `arm` (its last sample at or before t), or
/// nullptr when the trajectory has no sample by then.
const std::vector<double>* heldAt(const JointTrajectory& arm, double t) {
    const auto end = std::upper_bound(arm.times.begin(), arm.times.end(), t + 1e-9);
    if (end == arm.times.begin()) return nullptr;
    return &arm.points[std::size_t(end - arm.times.begin() - 1)];
}

} // namespace

core::Json ExecutionMetrics::toJson() const {
    return core::Json{{"duration", duration},         {"baseTravel", baseTravel},
                      {"baseRotation", baseRotation}, {"armPathLength", armPathLength},
                      {"baseMoves", baseMoves},       {"gripperEvents", gripperEvents},
                      {"lowerBound", bound},          {"lowerBoundBase", boundBase},
                      {"lowerBoundArm", boundArm},    {"lowerBoundArmAll", boundArmAll},
                      {"durationOverBound", ratio()}};
}

ExecutionMetrics ExecutionMetrics::fromJson(const core::Json& j) {
    ExecutionMetrics m;
    m.duration = number(j, "duration");
    m.baseTravel = number(j, "baseTravel");
    m.baseRotation = number(j, "baseRotation");
    m.armPathLength = number(j, "armPathLength");
    m.baseMoves = static_cast<int>(number(j, "baseMoves"));
    m.gripperEvents = static_cast<int>(number(j, "gripperEvents"));
    m.bound = number(j, "lowerBound");
    m.boundBase = number(j, "lowerBoundBase");
    m.boundArm = number(j, "lowerBoundArm");
    m.boundArmAll = number(j, "lowerBoundArmAll");
    return m;
}

ExecutionMetrics computeMetrics(const ExecutionRecord& record, const MotionLimits& limits) {
    ExecutionMetrics m;
    // The arm's key configurations: its first one, then the one at each grasp or release.
    std::vector<std::vector<double>> keys;
    std::vector<std::string> keyJoints;
    std::vector<double> current; // the arm's configuration at the end of the last action
    for (const ActionTrajectory& a : record.trajectories) {
        m.duration = std::max(m.duration, a.endTime);

        const BaseTrajectory& b = a.base;
        double travel = 0.0;
        double rotation = 0.0;
        for (std::size_t i = 1; i < b.poses.size(); ++i) {
            travel += std::hypot(b.poses[i].x - b.poses[i - 1].x, b.poses[i].y - b.poses[i - 1].y);
            rotation += yawChange(b.poses[i - 1].theta, b.poses[i].theta);
        }
        m.baseTravel += travel;
        m.baseRotation += rotation;
        if (travel > kStill || rotation > kStill) {
            ++m.baseMoves;
            const BasePose& from = b.poses.front();
            const BasePose& to = b.poses.back();
            double t = 0.0;
            if (limits.baseSpeed > 0)
                t = std::hypot(to.x - from.x, to.y - from.y) / limits.baseSpeed;
            if (limits.baseYawRate > 0)
                t = std::max(t, yawChange(from.theta, to.theta) / limits.baseYawRate);
            m.boundBase += t;
        }

        const JointTrajectory& arm = a.arm;
        for (std::size_t i = 1; i < arm.points.size(); ++i) {
            double s = 0.0;
            for (std::size_t k = 0; k < arm.points[i].size(); ++k) {
                const double d = arm.points[i][k] - arm.points[i - 1][k];
                s += d * d;
            }
            m.armPathLength += std::sqrt(s);
        }
        if (keys.empty() && !arm.points.empty()) {
            keys.push_back(arm.points.front());
            keyJoints = arm.jointNames;
        }
        std::vector<const AttachmentEvent*> events;
        for (const auto& e : a.attachments)
            events.push_back(&e);
        std::ranges::stable_sort(events, {}, [](const AttachmentEvent* e) { return e->time; });
        for (const AttachmentEvent* e : events) {
            ++m.gripperEvents;
            // Before this action's first arm sample the arm is where the last one left it.
            const std::vector<double>* q =
                arm.jointNames == keyJoints ? heldAt(arm, e->time) : nullptr;
            if (!q && !current.empty()) q = &current;
            if (q) keys.push_back(*q);
        }
        if (!arm.points.empty() && arm.jointNames == keyJoints) current = arm.points.back();
    }

    std::vector<double> vmax(keyJoints.size(), 0.0);
    std::vector<char> driving(keyJoints.size(), 0);
    for (std::size_t k = 0; k < keyJoints.size(); ++k) {
        if (auto it = limits.jointVelocity.find(keyJoints[k]); it != limits.jointVelocity.end())
            vmax[k] = it->second;
        driving[k] =
            std::ranges::find(limits.whileDriving, keyJoints[k]) != limits.whileDriving.end();
    }
    double allJoints = 0.0; // every arm move with all its joints, the base overlapped
    for (std::size_t i = 1; i < keys.size(); ++i) {
        double t = 0.0, all = 0.0;
        for (std::size_t k = 0; k < vmax.size() && k < keys[i].size(); ++k) {
            if (vmax[k] <= 0) continue;
            const double tk = std::abs(keys[i][k] - keys[i - 1][k]) / vmax[k];
            all = std::max(all, tk);
            if (!driving[k]) t = std::max(t, tk);
        }
        m.boundArm += t;
        allJoints += all;
    }
    m.boundArmAll = allJoints;
    m.bound = std::max(m.boundBase + m.boundArm, allJoints);
    return m;
}

} // namespace ts::tamp
