// SPDX-License-Identifier: Apache-2.0
#pragma once

// Timed trajectories produced by the executors, in a plain form the record, the GUI's
// animation and JSON share. Times are seconds from the start of the whole execution.

#include <string>
#include <vector>

#include "tamp/symbolic_state.h"

namespace ts::tamp {

/// Joint-space samples: points[i] has one value per name, reached at times[i].
struct JointTrajectory {
    std::vector<std::string> jointNames;
    std::vector<double> times;
    std::vector<std::vector<double>> points;
    [[nodiscard]] bool empty() const { return times.empty(); }
    [[nodiscard]] double duration() const {
        return times.empty() ? 0.0 : times.back() - times.front();
    }
};

/// Planar base samples (world frame).
struct BaseTrajectory {
    std::vector<double> times;
    std::vector<BasePose> poses;
    [[nodiscard]] bool empty() const { return times.empty(); }
    [[nodiscard]] double duration() const {
        return times.empty() ? 0.0 : times.back() - times.front();
    }
};

/// An item changing parent at `time`: attached to the gripper (parent = the arm's name) or
/// released onto a support at `position`/`yaw` (world frame).
struct AttachmentEvent {
    double time = 0.0;
    std::string item;
    std::string parent;
    Vec3 position;
    double yaw = 0.0;
};

/// Everything one executed action moved, on the common time axis.
struct ActionTrajectory {
    std::string action; ///< "(pick c1 table-1 robot c1_pos up_pos b0)"
    int iteration = 0;
    double startTime = 0.0;
    double endTime = 0.0;
    BaseTrajectory base;
    JointTrajectory arm;     ///< torso + arm joints
    JointTrajectory gripper; ///< finger joints
    std::vector<AttachmentEvent> attachments;
};

} // namespace ts::tamp
