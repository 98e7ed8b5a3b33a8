// SPDX-License-Identifier: Apache-2.0
#pragma once

// The lifted PDDL syntax tree, as parsed (parser.h) and printed (writer.h). Names are stored
// lower-case (PDDL is case-insensitive); variables keep their leading '?'. Every node carries
// its source position; positions never take part in equality, so parse(print(x)) == x.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/result.h"

namespace ts::pddl {

/// A 1-based line/column in the file named by the enclosing Domain or Problem.
struct Pos {
    int line = 0;
    int column = 0;
    friend bool operator==(const Pos&, const Pos&) { return true; } // positions are metadata
};

/// A name with its type: `?x - (either a b)` has types {a, b}; an untyped name has {object}.
struct TypedName {
    std::string name;
    std::vector<std::string> types;
    Pos pos;
    friend bool operator==(const TypedName&, const TypedName&) = default;
};

struct TypeDecl {
    std::string name;
    std::vector<std::string> parents; ///< more than one: declared `- (either a b)`
    Pos pos;
    friend bool operator==(const TypeDecl&, const TypeDecl&) = default;
};

struct PredicateDecl {
    std::string name;
    std::vector<TypedName> params;
    Pos pos;
    friend bool operator==(const PredicateDecl&, const PredicateDecl&) = default;
};

/// A numeric function, as :action-costs allows: (total-cost) and static cost tables.
struct FunctionDecl {
    std::string name;
    std::vector<TypedName> params;
    Pos pos;
    friend bool operator==(const FunctionDecl&, const FunctionDecl&) = default;
};

struct Term {
    std::string name; ///< "?x" for a variable, otherwise an object or constant
    Pos pos;
    [[nodiscard]] bool isVariable() const { return !name.empty() && name[0] == '?'; }
    friend bool operator==(const Term&, const Term&) = default;
};

struct Atom {
    std::string predicate; ///< "=" for equality
    std::vector<Term> args;
    Pos pos;
    friend bool operator==(const Atom&, const Atom&) = default;
};

/// A goal description (precondition, effect condition, goal).
struct Condition {
    enum class Kind : std::uint8_t { And, Or, Not, Imply, Exists, Forall, Atom };
    Kind kind = Kind::And;            ///< an empty And is "true"
    Atom atom;                        ///< Kind::Atom
    std::vector<TypedName> variables; ///< Exists, Forall
    std::vector<Condition> children;  ///< And/Or: any; Not: 1; Imply: 2; quantifiers: 1
    Pos pos;
    friend bool operator==(const Condition&, const Condition&) = default;
};

/// A numeric expression of an (increase (total-cost) X) effect: a number or a function term.
struct CostExpr {
    bool isNumber = true;
    std::int64_t number = 0;
    Atom function; ///< when !isNumber: (name args...)
    Pos pos;
    friend bool operator==(const CostExpr&, const CostExpr&) = default;
};

struct Effect {
    enum class Kind : std::uint8_t { And, Add, Delete, Forall, When, IncreaseCost };
    Kind kind = Kind::And;
    Atom atom;                        ///< Add, Delete
    std::vector<TypedName> variables; ///< Forall
    Condition condition;              ///< When
    std::vector<Effect> children;     ///< And: any; Forall, When: 1
    CostExpr cost;                    ///< IncreaseCost
    Pos pos;
    friend bool operator==(const Effect&, const Effect&) = default;
};

struct Action {
    std::string name;
    std::vector<TypedName> params;
    bool hasPrecondition = false;
    Condition precondition;
    bool hasEffect = false;
    Effect effect;
    Pos pos;
    friend bool operator==(const Action&, const Action&) = default;
};

/// A rule of a derived predicate (PDDL 2.2 :derived-predicates, as Fast Downward reads it):
/// `(:derived (predicate ?x - t ...) body)`. The predicate is declared in :predicates (or by
/// its first rule); it is true exactly when some rule's body holds, evaluated to a fixpoint
/// stratum by stratum (stratify()); no action effect and no :init fact may name it.
struct DerivedAxiom {
    std::string predicate;
    std::vector<TypedName> params; ///< the head's variables, typed
    Condition body;
    Pos pos;
    friend bool operator==(const DerivedAxiom&, const DerivedAxiom&) = default;
};

struct Domain {
    std::string name;
    std::string fileName;                  ///< not compared
    std::vector<std::string> requirements; ///< without ':' ("strips", "typing", ...)
    std::vector<TypeDecl> types;
    std::vector<TypedName> constants;
    std::vector<PredicateDecl> predicates;
    std::vector<FunctionDecl> functions;
    std::vector<Action> actions;
    std::vector<DerivedAxiom> axioms;
    Pos pos;
    /// Accepted oddities (a type declared twice with the same parents, as FF and Fast
    /// Downward accept), with file:line; not compared.
    std::vector<core::Error> warnings;

    [[nodiscard]] const PredicateDecl* findPredicate(const std::string& name) const;
    [[nodiscard]] const FunctionDecl* findFunction(const std::string& name) const;
    [[nodiscard]] const Action* findAction(const std::string& name) const;
    [[nodiscard]] bool hasRequirement(const std::string& name) const;
    /// Whether some :derived rule defines the predicate.
    [[nodiscard]] bool isDerived(const std::string& predicate) const;
    friend bool operator==(const Domain& a, const Domain& b);
};

/// A ground numeric fact of the initial state: (= (name args...) value).
struct NumericFact {
    Atom function;
    std::int64_t value = 0;
    Pos pos;
    friend bool operator==(const NumericFact&, const NumericFact&) = default;
};

struct Problem {
    std::string name;
    std::string fileName; ///< not compared
    std::string domainName;
    std::vector<std::string> requirements;
    std::vector<TypedName> objects;
    std::vector<Atom> init;
    std::vector<NumericFact> numericInit;
    bool hasGoal = false;
    Condition goal;
    bool minimizeTotalCost = false; ///< (:metric minimize (total-cost))
    Pos pos;
    /// Accepted oddities (an object declared again with a domain constant's name and type),
    /// with file:line; not compared.
    std::vector<core::Error> warnings;
    friend bool operator==(const Problem& a, const Problem& b);
};

/// The stratum of every derived predicate: a rule's head lies in a stratum at least as high
/// as every derived predicate its body uses positively, and strictly higher than every one it
/// uses negatively (after pushing negations inward: `imply` negates its condition). Strata
/// are 0, 1, ...; the lowest possible are chosen. Fails (BadInput, at the offending rule) when
/// a derived predicate depends negatively on itself through the rules.
[[nodiscard]] core::Result<std::map<std::string, int>> stratify(const Domain& domain,
                                                                const std::string& fileName = {});

/// Whether `type` equals `ancestor` or inherits from it (through any parent), given the
/// domain's type declarations. Every type inherits from "object".
[[nodiscard]] bool isSubtype(const Domain& domain, const std::string& type,
                             const std::string& ancestor);

} // namespace ts::pddl
