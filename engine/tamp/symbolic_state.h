// SPDX-License-Identifier: Apache-2.0
#pragma once

// The symbolic side of the task-and-motion loop (thesis section 6.4): the PDDL objects and
// true facts of the current state, plus the geometric meaning of every position object,
// printed as a PDDL problem for the task planner.
//
// Facts follow the thesis's defaults: base_path and base_close_to are true for every pair
// unless inference has learned otherwise (stored as exceptions), block is false unless
// learned; attached_to, obj_at, free, graspable, free_pos, arm_at and base_at are explicit.

#include <compare>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace ts::tamp {

/// One ground literal, e.g. (block c1 c2 c1_pos c2_pos). `positive` false prints
/// (not (...)), used for learned facts and negated goal atoms.
struct Atom {
    std::string predicate;
    std::vector<std::string> args;
    bool positive = true;

    [[nodiscard]] std::string toString() const; ///< "(p a b)" or "(not (p a b))"
    [[nodiscard]] Atom positiveAtom() const { return {predicate, args, true}; }
    friend auto operator<=>(const Atom&, const Atom&) = default;
    friend bool operator==(const Atom&, const Atom&) = default;
};

/// Parses "(p a b)", "(not (p a b))" or "p a b" (lower-cased). Bad input on anything else.
[[nodiscard]] core::Result<Atom> parseAtom(std::string_view text);

/// One step of a plan: "(pick c1 table-1 robot c1_pos up_pos b0)".
struct ActionCall {
    std::string name;
    std::vector<std::string> args;
    [[nodiscard]] std::string toString() const;
    [[nodiscard]] const std::string& arg(std::size_t i) const; ///< empty when out of range
    friend bool operator==(const ActionCall&, const ActionCall&) = default;
};
[[nodiscard]] core::Result<ActionCall> parseActionCall(std::string_view text);

/// A PDDL-safe object name: lower case, [a-z0-9_-], starting with a letter.
[[nodiscard]] std::string pddlName(std::string_view name);

struct Vec3 {
    double x = 0, y = 0, z = 0;
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// A planar base pose in the world frame (m, m, rad).
struct BasePose {
    double x = 0, y = 0, theta = 0;
    friend bool operator==(const BasePose&, const BasePose&) = default;
};

/// The geometric meaning of an arm_pos object: where an item rests (its centre, world
/// frame, and yaw), on which support it lies, and whether it was sampled by inference.
struct ArmPosInfo {
    std::string support; ///< PDDL name of the item it lies on ("" for up_pos)
    Vec3 position;
    double yaw = 0.0;
    bool sampled = false;
    /// A pinned placement: the item whose goal pins it here ("" otherwise). Only that item
    /// is placed here; the spot is never retired and is free again when the item leaves.
    std::string pinnedFor;
};

struct BasePosInfo {
    BasePose pose;
    std::string near; ///< furniture it was sampled near ("" for the start pose / ik_base)
};

inline constexpr const char* kUpPos = "up_pos";   ///< domain constant
inline constexpr const char* kIkBase = "ik_base"; ///< domain constant
inline constexpr const char* kStartBase = "initial_base_pos";

class SymbolicState {
public:
    enum class Type { Item, Arm, ArmPos, BasePos };

    /// Registers objects. Names must be PDDL-safe (pddlName) and unique.
    core::Status addItem(const std::string& name, bool graspable, bool support);
    core::Status addArm(const std::string& name);
    core::Status addArmPos(const std::string& name, ArmPosInfo info);
    core::Status addBasePos(const std::string& name, BasePosInfo info);

    [[nodiscard]] bool hasObject(const std::string& name) const;
    [[nodiscard]] std::optional<Type> typeOf(const std::string& name) const;
    [[nodiscard]] const std::vector<std::string>& items() const { return items_; }
    [[nodiscard]] const std::vector<std::string>& supports() const { return supports_; }
    [[nodiscard]] const std::vector<std::string>& arms() const { return arms_; }
    [[nodiscard]] const std::vector<std::string>& armPositions() const { return armPosOrder_; }
    [[nodiscard]] const std::vector<std::string>& basePositions() const { return basePosOrder_; }
    [[nodiscard]] bool isGraspable(const std::string& item) const;
    [[nodiscard]] bool isSupport(const std::string& item) const;
    [[nodiscard]] const ArmPosInfo* armPos(const std::string& name) const;
    [[nodiscard]] const BasePosInfo* basePos(const std::string& name) const;
    void setBasePose(const std::string& name, BasePose pose); ///< e.g. where ik_base is now

    /// A fresh name "<stem><n>" not yet used by any object.
    [[nodiscard]] std::string freshName(const std::string& stem) const;

    /// Sets a fact true or false (atom.positive is ignored: `value` decides). Works for the
    /// default-true predicates too (stored as exceptions).
    void set(const Atom& atom, bool value);
    [[nodiscard]] bool holds(const Atom& atom) const; ///< honours atom.positive
    /// Every true fact, defaults expanded, in a stable order.
    [[nodiscard]] std::vector<Atom> trueFacts() const;

    /// Learned facts currently in force: block facts and falsified defaults.
    [[nodiscard]] std::vector<Atom> learnedFacts() const;
    [[nodiscard]] std::vector<Atom> blockFacts() const;
    void clearBlocks();
    /// Forgets learned (not (base_close_to * base)) facts for one base pose, e.g. when
    /// ik_base starts to denote a new pose.
    void resetBaseFacts(const std::string& base);

    /// Current symbolic placement: the support an item is attached to, its position
    /// object, the arm holding it, the base and arm position.
    [[nodiscard]] std::string supportOf(const std::string& item) const;
    [[nodiscard]] std::string positionOf(const std::string& item) const;
    [[nodiscard]] std::string currentBase() const;
    [[nodiscard]] std::string currentArmPos() const;
    /// Items resting on `support`, with their position objects.
    [[nodiscard]] std::vector<std::pair<std::string, std::string>>
    itemsOn(const std::string& support) const;
    /// itemsOn for every support at once, in one pass (support → items in item order).
    [[nodiscard]] std::map<std::string, std::vector<std::pair<std::string, std::string>>>
    itemsBySupport() const;
    /// Place positions still free on `support`.
    [[nodiscard]] std::vector<std::string> freePositions(const std::string& support) const;

    /// Checks an action's preconditions against this state (the domain's semantics) and
    /// applies its effects. Bad input with the reason when it does not apply.
    core::Status apply(const ActionCall& call);

    /// Every atom names known objects with the right arity for the domain's predicates.
    core::Status validateGoal(const std::vector<Atom>& goal) const;
    [[nodiscard]] bool goalHolds(const std::vector<Atom>& goal) const;

    /// The state and goal as a PDDL problem for domain `tiago` (constants up_pos, ik_base
    /// are not redeclared). `relevantOnly` leaves out the graspable items no plan can need
    /// yet (not in the goal, in no block fact, not held, not stacked with such an item) with
    /// their positions and facts: no action on them helps the goal, and the forall of pick
    /// and place only reads them through block facts. Grounding then scales with the items
    /// in play, not the world's size (the warehouse's 60 items).
    [[nodiscard]] std::string problemText(const std::vector<Atom>& goal,
                                          const std::string& problemName,
                                          bool relevantOnly = false) const;

private:
    std::map<std::string, Type> types_;
    std::vector<std::string> items_, supports_, arms_, armPosOrder_, basePosOrder_;
    std::set<std::string> graspable_, supportSet_;
    std::map<std::string, ArmPosInfo> armPos_;
    std::map<std::string, BasePosInfo> basePos_;
    std::set<Atom> facts_;     ///< explicit true facts (positive atoms)
    std::set<Atom> falsified_; ///< default-true facts learned false

    [[nodiscard]] static bool defaultTrue(const std::string& predicate);
    [[nodiscard]] bool inDefaultDomain(const Atom& atom) const;
    core::Status addObject(const std::string& name, Type type);
};

/// Arity and argument types of the domain's predicates (name → types).
[[nodiscard]] const std::map<std::string, std::vector<SymbolicState::Type>>& domainPredicates();

} // namespace ts::tamp
