// SPDX-License-Identifier: Apache-2.0
#pragma once

// The ground task: the compact, indexed form that every search and heuristic works on
// (the Fast Downward idea: translate once, search on integers). Produced by the grounder
// from a parsed domain + problem; searches never see the lifted PDDL.
//
// Semantics:
// - A state is a set of true facts (propositions), indexed 0 .. facts.size()-1.
// - Only positive conditions appear: negative literals in the PDDL are compiled by the
//   grounder into complementary facts ("not-p", maintained by every action that adds or
//   deletes p), as FF does. So relaxed heuristics stay correct without special cases.
// - An action is applicable in s when every fact of `pre` is in s and every clause of
//   `clauses` has at least one fact in s (clauses keep disjunctive preconditions compact
//   instead of splitting the action; the forall/imply preconditions of the thesis's
//   domain become such clauses). Heuristics treat a clause as reached when its cheapest
//   fact is reached; LM-cut works on splitDisjunctions(task).
// - Applying an action: evaluate every conditional effect's condition in s (the state
//   before the action), then remove the deletes of the action and of the triggered
//   effects, then insert the adds (add after delete, as in PDDL and Fast Downward).
// - cost >= 0. With unitCost true every action costs 1 and plan cost is plan length.
// - Derived predicates (axioms, as in Fast Downward): the facts of `derivedFacts` are not
//   changed by actions but computed from the others after every transition and in the
//   initial state (AxiomEvaluator, axioms.h): all false, then layer by layer every axiom
//   whose body holds makes its head true, to a fixpoint; after its layer, the negation fact
//   of each derived fact of that layer (NegatedDerived) is set to its complement. An axiom's
//   body uses derived facts of its own or lower layers and negations of lower layers only.
//   States always hold the result, so preconditions, goals and effect conditions read
//   derived facts like any other. Relaxed heuristics treat an axiom as an action of cost 0
//   and a negated derived fact as reachable at cost 0 (an over-approximation, so h_max and
//   LM-cut stay admissible).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace ts::pddl {

using FactId = std::int32_t;
using ActionId = std::int32_t;

struct ConditionalEffect {
    std::vector<FactId> condition; ///< conjunction of facts, sorted, unique
    std::vector<FactId> add;
    std::vector<FactId> del;
};

/// A parameter that the grounder compiled out of the action (GroundOptions::
/// compileFreeParameters): its value is the object of the one choice whose fact holds in the
/// state the action is applied in.
struct FreeParameter {
    std::int32_t argument = 0; ///< index among the action's PDDL parameters
    std::vector<std::pair<FactId, std::string>> choices;
};

struct GroundAction {
    /// "(pick c1 shelf-3 arm p1 up_pos b0)"; a free parameter shows as its variable
    /// ("?curr_arm_pos") until planSteps() (search.h) resolves it.
    std::string name;
    std::vector<FactId> pre;                  ///< sorted, unique
    std::vector<std::vector<FactId>> clauses; ///< each: a disjunction, sorted, unique
    std::vector<FactId> add;                  ///< unconditional, sorted, unique
    std::vector<FactId> del;                  ///< unconditional, sorted, unique
    std::vector<ConditionalEffect> effects;   ///< conditional effects
    std::int64_t cost = 1;
    std::vector<FreeParameter> freeParameters; ///< empty unless compiled
};

/// head :- body (a conjunction), in `layer`.
struct GroundAxiom {
    std::vector<FactId> body; ///< sorted, unique
    FactId head = -1;
    std::int32_t layer = 0;
};

/// "(not (d ...))": the complement of derived fact `of`, set after `of`'s layer.
struct NegatedDerived {
    FactId fact = -1;
    FactId of = -1;
    std::int32_t layer = 0;
};

struct GroundingStats {
    std::size_t actions = 0;
    std::size_t facts = 0;
    double seconds = 0.0;
};

struct GroundTask {
    std::vector<std::string> facts; ///< fact names: "(at truck1 loc2)", "(not (free arm))"
    std::vector<GroundAction> actions;
    std::vector<FactId> init;                     ///< the true facts of the initial state, sorted
    std::vector<FactId> goal;                     ///< conjunction, sorted (goal clauses below)
    std::vector<std::vector<FactId>> goalClauses; ///< disjunctive goal parts
    bool unitCost = true;                         ///< no :action-costs metric: every action costs 1
    std::vector<GroundAxiom> axioms;              ///< sorted by layer; empty without :derived
    std::vector<FactId> derivedFacts;             ///< every fact set by axioms, sorted
    std::vector<NegatedDerived> negatedDerived;   ///< sorted by layer
    GroundingStats stats;
};

/// A copy of the task in which every action with clauses is replaced by one action per
/// combination of chosen disjuncts (duplicates and dominated copies removed), and goal
/// clauses by auxiliary goal-achieving actions of cost 0. Needed by LM-cut, which is
/// defined for STRIPS only. Exponential in the number of clauses per action in the worst
/// case; the grounder keeps clause counts small by pruning static facts.
/// Axioms become actions of cost 0 (and an action without precondition achieves each
/// negated derived fact): the relaxation heuristics use.
[[nodiscard]] GroundTask splitDisjunctions(const GroundTask& task);

/// The relaxed view of the axioms: one action of cost 0 per axiom (body → head) and one
/// without precondition per negated derived fact, named "(axiom ...)". Ids of these actions
/// in a relaxed task start after task.actions.
[[nodiscard]] std::vector<GroundAction> axiomActions(const GroundTask& task);

} // namespace ts::pddl
