// SPDX-License-Identifier: Apache-2.0
#pragma once

// ADL → conditional-effect STRIPS, lifted part: objects and types resolved to integer ids,
// conditions in negation normal form (imply and negated quantifiers pushed inward),
// existential quantifiers at the top of a precondition turned into extra parameters, nested
// when/forall effects flattened into (forall-variables, condition, adds, deletes) groups,
// and the body of every quantifier-free forall precomputed in clause form so that the
// grounder can expand it against the static facts instead of the cross product of its
// variables' domains. The grounder (grounder.h) instantiates this.

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"

namespace ts::pddl {

/// A variable slot or an object id.
struct LTerm {
    bool isVar = false;
    std::int32_t index = 0;
};

struct LLit {
    std::int32_t predicate = -1; ///< -1: equality
    std::vector<LTerm> args;
    bool negated = false;
};

struct LFormula {
    enum class Kind : std::uint8_t { True, False, Lit, And, Or, Forall, Exists };
    Kind kind = Kind::True;
    LLit lit;
    std::vector<LFormula> children;
    std::vector<std::int32_t> vars; ///< quantified slots
    /// Forall with a quantifier-free body: the body as a conjunction of clauses.
    bool hasClauses = false;
    std::vector<std::vector<LLit>> clauses;
};

struct LEffect {
    std::vector<std::int32_t> vars; ///< forall slots (outermost first)
    LFormula condition;             ///< True when unconditional
    std::vector<LLit> adds;
    std::vector<LLit> dels;
};

struct LCostTerm {
    std::int32_t function = -1;
    std::vector<LTerm> args;
};

/// A parameter compiled away (see NormaliseOptions::compileFreeParameters): it occurred only
/// in the positive precondition `atom` and in its delete; `atom` is a fluent of which at most
/// one instance per value of its other arguments holds in every reachable state, and that
/// number never changes. The action then deletes every instance of `atom` (a no-op for the
/// false ones) and requires one instance with its other arguments in the initial state.
struct LFreeParameter {
    std::int32_t slot = -1; ///< the parameter (also its position in the action's name)
    std::string variable;   ///< "?curr_arm_pos", kept in the ground action's name
    LLit atom;
    std::int32_t position = -1; ///< of the parameter among atom.args
};

struct LAction {
    std::string name;
    std::int32_t source = 0;              ///< index of the domain's action (split actions share it)
    std::int32_t visibleParams = 0;       ///< slots 0.. are the PDDL parameters
    std::vector<std::int32_t> paramSlots; ///< instantiated slots (params + lifted exists)
    std::vector<std::vector<std::int32_t>> slotDomain; ///< objects per slot, sorted
    LFormula pre;
    std::vector<LLit> joinAtoms; ///< positive atoms of the top-level conjunction
    std::vector<LLit> checks;    ///< other top-level literals (equality, negative)
    std::vector<LEffect> effects;
    std::int64_t costConstant = 0;
    std::vector<LCostTerm> costTerms;
    bool hasCostEffect = false;
    std::vector<LFreeParameter> freeParameters;
    /// >= 0: not an action but a rule of a derived predicate (its stratum): the precondition
    /// is the rule's body, the one add effect its head, the cost 0.
    std::int32_t axiomLayer = -1;
};

struct LPredicate {
    std::string name;
    std::int32_t arity = 0;
    bool isStatic = true; ///< in no effect of any action, not derived
    std::int32_t derivedLayer = -1; ///< >= 0: a derived predicate, in this stratum
};

struct LTask {
    std::vector<std::string> objects;
    std::unordered_map<std::string, std::int32_t> objectIndex;
    std::vector<LPredicate> predicates;
    std::vector<std::string> functions;
    std::vector<LAction> actions; ///< the actions, then the rules of derived predicates
    std::vector<std::pair<std::int32_t, std::vector<std::int32_t>>> init; ///< (pred, args)
    /// (function, args...) → value, for action costs.
    std::vector<std::pair<std::vector<std::int32_t>, std::int64_t>> numericInit;
    LFormula goal;
    std::vector<std::vector<std::int32_t>> goalSlotDomain;
    bool metric = false; ///< minimize total-cost
};

struct NormaliseOptions {
    /// Compiles parameters that are functionally determined by the state (TIAGo's
    /// ?curr_arm_pos of pick/place/move_arm) out of the action: one ground action instead of
    /// one per value. Ground actions then carry GroundAction::freeParameters and their names
    /// a "?variable" slot; planSteps() (search.h) resolves it along a plan.
    bool compileFreeParameters = false;
};

[[nodiscard]] core::Result<LTask> normalise(const Domain& domain, const Problem& problem,
                                            const NormaliseOptions& options = {});

} // namespace ts::pddl
