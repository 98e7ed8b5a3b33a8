// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the task-and-motion loop needs from geometry, as one abstract interface: the world
// as symbols, the four executors (thesis section 6.1), pose sampling for inference
// (section 6.4.1) and the final check in geometry. The real implementation over the
// world, IK and motion modules is GeometricBackend (geometric_backend.h); tests script one.
//
// A backend owns its own copy of the world and is used from one thread at a time.

#include <optional>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/result.h"
#include "core/rng.h"
#include "tamp/symbolic_state.h"
#include "tamp/trajectory.h"
#include "world/goal_pin.h"

namespace ts::tamp {

/// One physical thing as the symbolic layer sees it. Names are PDDL-safe.
struct ItemInfo {
    std::string name;
    std::string reference; ///< the support it rests on ("" for furniture on the floor)
    bool graspable = false;
    bool support = false; ///< furniture with a support surface things can be placed on
    Vec3 position;        ///< centre, world frame
    double yaw = 0.0;
    Vec3 size; ///< bounding box extents (m), for the sampler's test box
    /// The turn about the vertical that maps the item's shape onto itself: 2π for none, π
    /// for a box, π/2 for a square box, 0 for any turn (an upright cylinder, a sphere).
    double yawPeriod = 2 * 3.14159265358979323846;
    /// Has a flat top that can carry an item (an item's "top"): a support in the planner
    /// when a goal asks for something on it or something rests on it.
    bool surface = false;
};

/// How close a pinned item must end to its pin (documented in docs/world-format.md).
inline constexpr double kPinPositionTolerance = 0.01;                          ///< m
inline constexpr double kPinYawTolerance = 5.0 * 3.14159265358979323846 / 180; ///< rad

struct WorldSnapshot {
    std::vector<ItemInfo> items;
    std::string arm = "robot";
    BasePose base;
};

/// Why an action failed (the typed failures of thesis Tables 1 and 2).
enum class FailureKind {
    NoIk,                    ///< no IK solution (no grasp/place candidate reachable)
    IkCollidesWithReference, ///< every IK solution hits the support furniture
    IkCollidesWithItems,     ///< IK solutions hit other items: see collidingItems
    NoArmPath,               ///< RRT found no path
    NoBasePath,              ///< base planner found no path
    InvalidRequest,          ///< the action makes no sense in this world
    Cancelled,
};
[[nodiscard]] const char* toString(FailureKind kind);

struct ActionFailure {
    FailureKind kind = FailureKind::NoIk;
    std::string reason;                      ///< one sentence for the user
    std::vector<std::string> collidingItems; ///< PDDL names, for IkCollidesWithItems
    /// The world is not as it was before the action (the item is in the gripper or already
    /// released): the symbolic state no longer matches, so the loop cannot try again.
    bool worldChanged = false;
    /// The robot's limit that likely stops a NoIk / IkCollidesWithReference failure
    /// ("depth: its nearest side grasp is ..."); empty when none is known.
    std::string limit{};
};

/// Seconds spent per motion subsystem (accumulated into the loop's totals).
struct MotionTimes {
    double ik = 0.0;
    double armPlanning = 0.0;
    double basePlanning = 0.0;
    MotionTimes& operator+=(const MotionTimes& o) {
        ik += o.ik;
        armPlanning += o.armPlanning;
        basePlanning += o.basePlanning;
        return *this;
    }
};

struct ActionOutcome {
    bool ok = false;
    ActionFailure failure;       ///< when !ok
    ActionTrajectory trajectory; ///< when ok; times start at request.startTime
    BasePose finalBase;          ///< when ok
    Vec3 itemPosition;           ///< place: where the item now rests
    double itemYaw = 0.0;
    MotionTimes times;
};

struct PickRequest {
    std::string item, reference, arm;
    Vec3 itemPosition; ///< symbolic position the item is believed at
    double startTime = 0.0;
};

struct PlaceRequest {
    std::string item, reference, arm;
    Vec3 position; ///< target centre of the item, world frame
    double yaw = 0.0;
    double startTime = 0.0;
    /// A pinned placement: exactly this position and yaw (up to the item's symmetry), not
    /// a yaw chosen for the approach.
    bool pinned = false;
};

struct MoveBaseRequest {
    BasePose target;
    double startTime = 0.0;
};

struct MoveArmRequest {
    std::string target; ///< an arm configuration name (up_pos)
    double startTime = 0.0;
};

/// The result of checking the goal in geometry.
struct GoalCheck {
    bool ok = false;
    std::string reason; ///< when !ok: which atom fails or what collides
};

class Backend {
public:
    virtual ~Backend() = default;

    [[nodiscard]] virtual WorldSnapshot snapshot() const = 0;

    /// Executors: on success the world copy is updated (robot, attached items).
    virtual ActionOutcome pick(const PickRequest& request, const core::Deadline& stop) = 0;
    virtual ActionOutcome place(const PlaceRequest& request, const core::Deadline& stop) = 0;
    virtual ActionOutcome moveBase(const MoveBaseRequest& request, const core::Deadline& stop) = 0;
    virtual ActionOutcome moveArm(const MoveArmRequest& request, const core::Deadline& stop) = 0;

    /// A base pose near `furniture` on a free grid cell (Gaussian around it), or nullopt
    /// when none is found after the backend's attempts.
    virtual std::optional<BasePose> sampleBasePose(const std::string& furniture,
                                                   core::Rng& rng) = 0;
    /// A collision-free resting position for `item` on the support surface of `support`
    /// (Gaussian around its centre, tested with a box of the item's size), avoiding the
    /// `reserved` positions already promised to other items; nullopt when none fits.
    virtual std::optional<ArmPosInfo> samplePlacePosition(const std::string& item,
                                                          const std::string& support,
                                                          const std::vector<Vec3>& reserved,
                                                          core::Rng& rng) = 0;

    /// Why an item can never be picked or a support never receive an item, when the
    /// geometry proves it (an item inside a closed box, a surface smaller than the item);
    /// nullopt when nothing is known.
    virtual std::optional<std::string> provablyUnreachable(const std::string& item,
                                                           const std::string& support) const = 0;

    /// Where the pin of goal (attached_to item support) puts the item (world frame;
    /// `support` set, `pinnedFor` = the item), or bad input saying why the pin is refused:
    /// unknown names or surface (empty: the support's first), off the surface, inside
    /// something the robot cannot move. The default refuses every pin.
    [[nodiscard]] virtual core::Result<ArmPosInfo> resolvePin(const std::string& item,
                                                              const std::string& support,
                                                              const world::GoalPin& pin) const {
        (void)support;
        (void)pin;
        return core::fail(
            core::badInput("this backend cannot place " + item + " at a pinned placement"));
    }

    /// Checks in geometry that the scene is collision-free and every goal atom holds.
    [[nodiscard]] virtual GoalCheck checkGoal(const std::vector<Atom>& goal) const = 0;
};

} // namespace ts::tamp
