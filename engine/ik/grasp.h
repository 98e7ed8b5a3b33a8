// SPDX-License-Identifier: Apache-2.0
#pragma once

// Grasp candidates for boxes, cylinders and spheres (thesis 6.1.1, eq. 19-20), and the
// thesis's choice among them: the first candidate with a collision-free IK solution,
// otherwise the one with the fewest new objects in contact that hits neither the grasped
// object nor the furniture.
//
// Grasp frame convention (TIAGo gripper_grasping_frame): +x is the approach, pointing into
// the object; the fingers close along +-y; z completes the frame. A candidate places the
// grasp frame on the object's surface (plus `depth` inside).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/cancel.h"
#include "core/rng.h"
#include "geometry/pose.h"
#include "geometry/shape.h"
#include "ik/ik_solver.h"

namespace ts::ik {

struct GraspCandidate {
    Eigen::Isometry3d world_T_grasp = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d world_T_pregrasp = Eigen::Isometry3d::Identity(); ///< backed off along -x
    std::string label; ///< "side +x", "top", "cylinder 45 deg", ...
    bool top = false;  ///< approaches from above
    double width = 0;  ///< object extent between the fingers (m)
};

struct GraspOptions {
    bool allowTop = true; ///< the hampered world forbids top grasps (thesis 7.2)
    bool allowSide = true;
    double pregraspDistance = 0.10; ///< m back along the approach axis
    double depth = 0.0;             ///< m the grasp frame sits inside the surface
    double maxWidth = 0.088;        ///< gripper opening (m); wider faces are skipped
    /// Side grasps are raised so the grasp frame is at least this high above the object's
    /// lowest point (TIAGo's palm reaches 0.039 m below the grasp frame, plus d_safe), so
    /// the palm clears the surface the object stands on. Never above the object's top.
    double palmClearance = 0.05;
    /// Side grasps are also offered this far below the object's top (m) when that is at
    /// least 1 cm above the raised grasp: the forearm (TIAGo arm_5: a 0.066 m capsule) then
    /// clears the front edge of a shelf board it reaches over. 0 = off.
    double highGraspBelowTop = 0.01;
    int cylinderAngles = 8;  ///< alpha samples around the axis (eq. 19)
    int cylinderHeights = 1; ///< t samples in (-1, 1); 1 = mid-height only
    int sphereAzimuths = 8;  ///< phi samples (eq. 20)
    int spherePolar = 2;     ///< theta samples in the upper hemisphere incl. equator
};

/// Candidates for `shape` at world_T_object. Meshes use their bounding box. "Up" is world +z:
/// the face pointing most downwards is never used.
[[nodiscard]] std::vector<GraspCandidate> graspCandidates(const geometry::Shape& shape,
                                                          const geometry::Pose& world_T_object,
                                                          const GraspOptions& options = {});

/// Orders candidates so that those approaching away from `viewpoint` (e.g. the robot's base
/// position) come first (stable).
void sortByApproach(std::vector<GraspCandidate>& candidates, const Eigen::Vector3d& viewpoint);

struct GraspAttempt {
    GraspCandidate candidate;
    IkResult ik;
};

struct GraspChoice {
    /// Index into attempts of the chosen candidate, if any qualifies.
    std::optional<std::size_t> chosen;
    std::vector<GraspAttempt> attempts;
    /// Success: collision-free; CollidesWithObjects: the best has objects in the way;
    /// CollidesWithReference / NoSolution: no candidate qualifies (the most telling reason).
    IkStatus status = IkStatus::NoSolution;
    [[nodiscard]] const GraspAttempt* best() const { return chosen ? &attempts[*chosen] : nullptr; }
};

/// Runs IK on the candidates in order (request gives seed, reference, grasped object and the
/// objects that already block others; its target is replaced per candidate) and picks one.
[[nodiscard]] GraspChoice chooseGrasp(IkSolver& solver,
                                      const std::vector<GraspCandidate>& candidates,
                                      const IkRequest& request, core::Rng& rng,
                                      DistanceQuery* query, const core::CancelToken& token = {});

} // namespace ts::ik
