// SPDX-License-Identifier: Apache-2.0
#include "tamp/inference.h"

#include <algorithm>
#include <limits>

namespace ts::tamp {

const char* toString(FailureKind kind) {
    switch (kind) {
    case FailureKind::NoIk: return "no IK solution";
    case FailureKind::IkCollidesWithReference: return "IK collides with the reference";
    case FailureKind::IkCollidesWithItems: return "IK collides with items";
    case FailureKind::NoArmPath: return "no arm path";
    case FailureKind::NoBasePath: return "no base path";
    case FailureKind::InvalidRequest: return "invalid request";
    case FailureKind::Cancelled: return "cancelled";
    }
    return "?";
}

const char* toString(Verdict verdict) {
    switch (verdict) {
    case Verdict::Replan: return "replan";
    case Verdict::RetryPlace: return "retry place";
    case Verdict::Unsolvable: return "unsolvable";
    case Verdict::GaveUp: return "gave up";
    }
    return "?";
}

namespace {

Inference unsolvable(std::string reason) {
    Inference inf;
    inf.verdict = Verdict::Unsolvable;
    inf.reason = std::move(reason);
    return inf;
}

/// A base-pose limit ran out: the message says how many were tried and how to raise it.
Inference gaveUp(std::string what, int tried) {
    Inference inf;
    inf.verdict = Verdict::GaveUp;
    inf.reason = "gave up after " + std::to_string(tried) + " base poses: " + std::move(what) +
                 "; the limit is " + std::to_string(tried) +
                 " base poses per item, raise it with --max-base-poses";
    return inf;
}

/// " (likely limit: depth: ...)" when the backend named the robot's limit.
std::string limitClause(const ActionFailure& failure) {
    return failure.limit.empty() ? std::string() : " (likely limit: " + failure.limit + ")";
}

void moveBaseAway(Inference& inf, const std::string& ref, const std::string& base) {
    inf.learned.push_back(Atom{"base_close_to", {ref, base}, false});
    inf.samples.push_back({SampleRequest::Kind::BasePose, ref, {}});
}

void addUnique(std::vector<SampleRequest>& v, SampleRequest r) {
    v.push_back(std::move(r)); // duplicates are meaningful: each asks for one more pose
}

} // namespace

Inference inferFromFailure(const ActionCall& call, const ActionFailure& failure,
                           const SymbolicState& state, const InferenceMemory& memory) {
    if (failure.kind == FailureKind::Cancelled) return unsolvable("cancelled");
    if (failure.kind == FailureKind::InvalidRequest)
        return unsolvable(call.toString() + " cannot be executed: " + failure.reason);

    if (call.name == "move_arm")
        return unsolvable("the arm cannot move to " + call.arg(1) + ": " + failure.reason);

    if (call.name == "move_base") {
        if (failure.kind != FailureKind::NoBasePath)
            return unsolvable("the base cannot move to " + call.arg(1) + ": " + failure.reason);
        Inference inf;
        inf.learned.push_back(Atom{"base_path", {call.arg(0), call.arg(1)}, false});
        const BasePosInfo* target = state.basePos(call.arg(1));
        std::string near = target ? target->near : std::string();
        if (!near.empty()) inf.samples.push_back({SampleRequest::Kind::BasePose, near, {}});
        inf.reason = "no base path from " + call.arg(0) + " to " + call.arg(1);
        return inf;
    }

    if (call.name != "pick" && call.name != "place")
        return unsolvable("unknown action " + call.toString());

    const bool pick = call.name == "pick";
    const std::string& obj = call.arg(0);
    const std::string& ref = call.arg(1);
    const std::string& pos = call.arg(3);
    const std::string& base = call.arg(5);
    // A pinned spot is the goal itself: never swapped for another spot nor retired.
    const ArmPosInfo* posInfo = state.armPos(pos);
    const bool pinned = !pick && posInfo && !posInfo->pinnedFor.empty();
    const std::string spot = pinned ? " at its pinned placement" : "";

    switch (failure.kind) {
    case FailureKind::NoArmPath: {
        if (failure.worldChanged)
            return unsolvable("no arm path for " + call.toString() + " (" + failure.reason + ")");
        if (!pick && memory.placeRetries < kMaxPlaceReferenceRetries) {
            Inference inf;
            inf.verdict = Verdict::RetryPlace;
            inf.samples.push_back({SampleRequest::Kind::PlacePosition, ref, obj});
            inf.reason = "no arm path to place " + obj + " at " + pos +
                         "; trying another position (" + std::to_string(memory.placeRetries + 1) +
                         "/" + std::to_string(kMaxPlaceReferenceRetries) + ")";
            return inf;
        }
        auto it = memory.armPathBases.find(obj);
        int tried = it == memory.armPathBases.end() ? 0 : it->second;
        if (tried + 1 >= memory.baseLimit(kMaxArmPathBases))
            return gaveUp("no arm path for " + call.toString() + " (" + failure.reason + ")",
                          tried + 1);
        Inference inf;
        moveBaseAway(inf, ref, base);
        inf.reason = std::string("no arm path to ") + (pick ? "pick " : "place ") + obj +
                     " from base pose " + base + " (" + failure.reason + ")";
        return inf;
    }
    case FailureKind::NoBasePath:
        // Whole-body IK asked the base to move and the base planner refused: treat it as
        // the base pose being unsuitable for this support.
    case FailureKind::IkCollidesWithReference: {
        if (!pick && !pinned && failure.kind == FailureKind::IkCollidesWithReference &&
            memory.placeRetries < kMaxPlaceReferenceRetries) {
            // IK with base: the whole-body IK chooses the base itself, so a spot it can only
            // reach through the furniture is a bad spot, whatever the start pose; try
            // another one on the same surface first, as Table 2 does for "no IK".
            Inference inf;
            inf.verdict = Verdict::RetryPlace;
            inf.samples.push_back({SampleRequest::Kind::PlacePosition, ref, obj});
            inf.reason = "placing " + obj + " at " + pos + " collides with " + ref +
                         "; trying another position (" + std::to_string(memory.placeRetries + 1) +
                         "/" + std::to_string(kMaxPlaceReferenceRetries) + ")";
            return inf;
        }
        if (failure.kind == FailureKind::IkCollidesWithReference) {
            auto it = memory.referenceBases.find(obj);
            int tried = it == memory.referenceBases.end() ? 0 : it->second;
            if (tried + 1 >= memory.baseLimit(kMaxReferenceBases))
                return gaveUp(std::string("every IK solution to ") + (pick ? "grasp " : "place ") +
                                  obj + (pick ? " on " : " onto ") + ref + spot +
                                  " collides with " + ref + limitClause(failure),
                              tried + 1);
        }
        Inference inf;
        moveBaseAway(inf, ref, base);
        inf.reason = std::string(toString(failure.kind)) + " for " + obj + " at " + ref +
                     " from base pose " + base;
        return inf;
    }
    case FailureKind::NoIk: {
        if (!pick && !pinned && memory.placeRetries < kMaxPlaceRetries) {
            Inference inf;
            inf.verdict = Verdict::RetryPlace;
            inf.samples.push_back({SampleRequest::Kind::PlacePosition, ref, obj});
            inf.reason = "no IK to place " + obj + " at " + pos + "; trying another position (" +
                         std::to_string(memory.placeRetries + 1) + "/" +
                         std::to_string(kMaxPlaceRetries) + ")";
            return inf;
        }
        auto it = memory.noIkBases.find(obj);
        int tried = it == memory.noIkBases.end() ? 0 : it->second;
        if (tried + 1 >= memory.baseLimit(kMaxNoIkBases))
            return gaveUp(std::string("no IK solution to ") + (pick ? "grasp " : "place ") + obj +
                              (pick ? " on " : " onto ") + ref + spot + " (" + failure.reason +
                              ")" + limitClause(failure),
                          tried + 1);
        Inference inf;
        moveBaseAway(inf, ref, base);
        inf.reason = std::string("no IK to ") + (pick ? "pick " : "place ") + obj + spot +
                     " from base pose " + base;
        return inf;
    }
    case FailureKind::IkCollidesWithItems: {
        Inference inf;
        auto onRef = state.itemsOn(ref);
        bool outsider = false;
        for (const auto& x : failure.collidingItems) {
            if (x == obj) continue;
            auto hit = std::find_if(onRef.begin(), onRef.end(),
                                    [&](const auto& p) { return p.first == x; });
            if (hit == onRef.end() || hit->second.empty()) {
                outsider = true; // not on this support: only another approach helps
                continue;
            }
            const std::string& xPos = hit->second;
            Atom block{"block", {x, obj, xPos, pos}};
            Atom mutual{"block", {obj, x, pos, xPos}};
            if (state.holds(mutual)) {
                inf.doubleBlocking = true;
                continue;
            }
            if (state.holds(block)) continue;
            inf.learned.push_back(block);
            addUnique(inf.samples, {SampleRequest::Kind::PlacePosition, ref, x});
            // Crowded supports (thesis 7.3) often have no room left near the blockers:
            // also offer a spot on the least occupied other support.
            std::string roomiest;
            std::size_t fewest = std::numeric_limits<std::size_t>::max();
            for (const auto& sup : state.supports()) {
                if (sup == ref) continue;
                std::size_t n = state.itemsOn(sup).size();
                if (n < fewest) {
                    fewest = n;
                    roomiest = sup;
                }
            }
            if (!roomiest.empty())
                addUnique(inf.samples, {SampleRequest::Kind::PlacePosition, roomiest, x});
        }
        if (!pick && !inf.learned.empty()) {
            addUnique(inf.samples, {SampleRequest::Kind::PlacePosition, ref, obj});
            // The spot itself is crowded: whichever item the planner brings there next,
            // the arm meets the same neighbours. Retire it (the block facts alone only
            // rule out this item there, and the planner would try the next item).
            if (!pinned) inf.learned.push_back(Atom{"free_pos", {ref, pos}, false});
        }
        if (inf.doubleBlocking) {
            if (memory.doubleBlocks + 1 >= kMaxDoubleBlocks) {
                inf.clearBlocks = true;
                inf.learned.clear();
            }
            moveBaseAway(inf, ref, base);
            inf.reason = "double blocking around " + obj + " on " + ref +
                         (inf.clearBlocks ? ": block facts cleared, new base pose"
                                          : ": approaching from a new base pose");
            return inf;
        }
        if (outsider || inf.learned.empty()) {
            // Nothing new to learn about blockers on this support (they are elsewhere or
            // already known): try another approach.
            moveBaseAway(inf, ref, base);
        }
        inf.reason = std::string(pick ? "grasping " : "placing ") + obj + " collides with";
        for (const auto& x : failure.collidingItems)
            inf.reason += " " + x;
        return inf;
    }
    case FailureKind::InvalidRequest:
    case FailureKind::Cancelled: break;
    }
    return unsolvable(failure.reason);
}

std::vector<SampleRequest> inferFromNoPlan(const SymbolicState& state,
                                           const std::vector<Atom>& goal,
                                           const core::Deadline& deadline) {
    std::vector<SampleRequest> out;
    // Items by support once (a support index), not a scan of every item per support: a
    // stack of n boxes has n supports.
    const auto onSupport = state.itemsBySupport();
    std::map<std::string, std::vector<std::string>> wanted; // support → goal items
    for (const auto& g : goal) {
        if (!g.positive || g.predicate != "attached_to" || g.args.size() != 2) continue;
        if (!state.isSupport(g.args[1])) continue;
        if (state.holds(g)) continue;
        wanted[g.args[1]].push_back(g.args[0]);
    }
    for (const auto& s : state.supports()) {
        if (deadline.stop()) break; // the caller sees the stop; partial requests are fine
        auto free = state.freePositions(s);
        const auto on = onSupport.find(s);
        auto it = wanted.find(s);
        std::size_t need = it == wanted.end() ? 0 : it->second.size();
        std::size_t add = need > free.size() ? need - free.size() : 0;
        if (add == 0) add = 1; // room for relocating blockers or a fresh slot
        for (std::size_t k = 0; k < add; ++k) {
            std::string item;
            if (it != wanted.end() && k < it->second.size())
                item = it->second[k];
            else if (on != onSupport.end() && !on->second.empty())
                item = on->second.front().first;
            else if (!wanted.empty())
                item = wanted.begin()->second.front();
            out.push_back({SampleRequest::Kind::PlacePosition, s, item});
        }
        bool baseOk = state.holds(Atom{"base_close_to", {s, kIkBase}});
        for (const auto& b : state.basePositions())
            baseOk = baseOk || state.holds(Atom{"base_close_to", {s, b}});
        if (!baseOk) out.push_back({SampleRequest::Kind::BasePose, s, {}});
    }
    return out;
}

void applyInference(const Inference& inference, SymbolicState& state) {
    if (inference.clearBlocks) state.clearBlocks();
    for (const auto& a : inference.learned)
        state.set(a, a.positive);
}

} // namespace ts::tamp
