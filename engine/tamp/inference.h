// SPDX-License-Identifier: Apache-2.0
#pragma once

// Inference (thesis section 6.4.1, Tables 1 and 2, and the "IK with base" rules): turns a
// geometric refusal into learned facts and pose-sampling requests. Pure functions of the
// failure and the symbolic state, so the rules are tested without geometry.
//
// Rules:
// - pick/place, IK hits items on the same support: (block X Y posX posY) for each, and a
//   new place position on that support per blocking item, and one on the least occupied
//   other support (room to clear a crowded table); place: also one for the held item,
//   since its place position is now ruled out.
// - pick/place, IK hits the reference furniture, or pick finds no IK, or place finds no
//   IK kMaxPlaceRetries times: (not (base_close_to ref base)) and a new base pose near ref.
//   An item that found no IK from kMaxNoIkBases different base poses is unreachable, and
//   so is one whose IK hit the reference from kMaxReferenceBases base poses. Placing: a
//   reference hit first tries up to kMaxPlaceReferenceRetries other spots (the base is the IK's
//   choice with IK with base, so the spot is the problem).
// - place finds no IK: a new place position on the same surface, retried without
//   replanning, up to kMaxPlaceRetries times.
// - place at a pinned placement (ArmPosInfo::pinnedFor): the spot is the goal, so it is
//   never swapped for a sampled one nor retired; no IK or a reference hit moves the base
//   instead (and ends unsolvable after the same counts), items in the way become block facts.
// - move_base finds no path: (not (base_path from to)) and a new base pose near the
//   target's furniture.
// - pick/place, RRT finds no arm path to the target (nothing has moved yet): placing tries
//   up to kMaxPlaceReferenceRetries other spots first; then (not (base_close_to ref base))
//   and a new base pose near ref, and after kMaxArmPathBases base poses the item is
//   unreachable.
// - RRT fails after the world changed (retreating with the item), or move_arm fails:
//   unsolvable, with the reason.
// - Double blocking (the new (block X Y ..) while (block Y X ..) holds at the same
//   positions): the thesis clears every block fact and restarts. Here the mutual fact is
//   not added, the current base pose is ruled out for that support and a new one sampled,
//   so the next attempt approaches from another side while the consistent block facts are
//   kept; only after kMaxDoubleBlocks such rounds are all block facts cleared (the
//   thesis's restart), which keeps the search complete.

#include <map>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "tamp/backend.h"
#include "tamp/symbolic_state.h"

namespace ts::tamp {

inline constexpr int kMaxPlaceRetries = 10;
inline constexpr int kMaxNoIkBases = 4;
inline constexpr int kMaxDoubleBlocks = 3;
/// IK with base: the whole-body IK places the base itself, so when it hits the reference
/// furniture from this many start poses the item cannot be reached without it.
inline constexpr int kMaxReferenceBases = 8;
/// Placing into the furniture: other spots tried before a new base pose (the whole-body IK
/// seeded from a sampled base pose often succeeds where its own seeds did not).
inline constexpr int kMaxPlaceReferenceRetries = 3;
/// Base poses from which RRT found no arm path to an item before it counts as unreachable.
inline constexpr int kMaxArmPathBases = 4;

struct SampleRequest {
    enum class Kind { BasePose, PlacePosition };
    Kind kind = Kind::PlacePosition;
    std::string support; ///< furniture (base pose near it) or support (place position on it)
    std::string item;    ///< PlacePosition: the item whose size the test box takes
    friend bool operator==(const SampleRequest&, const SampleRequest&) = default;
};

enum class Verdict {
    Replan,     ///< learned something: ask the task planner again
    RetryPlace, ///< place again at a new position on the same surface, no replanning
    Unsolvable, ///< the goal cannot be reached: `reason` says why
    GaveUp,     ///< a sampling limit ran out (base poses per item): nothing is proved
};
[[nodiscard]] const char* toString(Verdict verdict);

struct Inference {
    Verdict verdict = Verdict::Replan;
    std::vector<Atom> learned; ///< positive: set true; negative: set false
    std::vector<SampleRequest> samples;
    bool clearBlocks = false; ///< double blocking fallback: forget every block fact first
    bool doubleBlocking = false;
    std::string reason; ///< one sentence
};

/// Counters the loop keeps across failures.
struct InferenceMemory {
    int placeRetries = 0;                      ///< for the current place action
    std::map<std::string, int> noIkBases;      ///< item → base poses that gave no IK
    std::map<std::string, int> referenceBases; ///< item → base poses whose IK hit the reference
    std::map<std::string, int> armPathBases;   ///< item → base poses with no arm path to it
    int doubleBlocks = 0;
    /// > 0: the base poses tried per item before giving up, for every failure kind
    /// (instead of kMaxNoIkBases, kMaxReferenceBases, kMaxArmPathBases).
    int maxBasePoses = 0;
    [[nodiscard]] int baseLimit(int fallback) const {
        return maxBasePoses > 0 ? maxBasePoses : fallback;
    }
};

/// The response to a failed action. `call` is the plan step as the planner wrote it.
[[nodiscard]] Inference inferFromFailure(const ActionCall& call, const ActionFailure& failure,
                                         const SymbolicState& state, const InferenceMemory& memory);

/// The response to "no plan": new place positions where the goal needs room (one per goal
/// item still to be placed on a support beyond the free positions there, at least one per
/// support) and a base pose near every support whose every base pose is ruled out.
/// O(supports · log facts); stops early (returning the requests so far) when `deadline`
/// stops.
[[nodiscard]] std::vector<SampleRequest>
inferFromNoPlan(const SymbolicState& state, const std::vector<Atom>& goal,
                const core::Deadline& deadline = core::Deadline());

/// Applies learned facts to the state (and clears blocks first when asked).
void applyInference(const Inference& inference, SymbolicState& state);

} // namespace ts::tamp
