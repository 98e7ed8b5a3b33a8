// SPDX-License-Identifier: Apache-2.0
#pragma once

// PDDL domain and problem parser with semantic checks. Supported: :strips :typing
// :negative-preconditions :disjunctive-preconditions :equality :existential-preconditions
// :universal-preconditions :quantified-preconditions :conditional-effects :adl
// :action-costs :derived-predicates (stratified, see stratify() in ast.h). Anything else
// (durative actions, numeric fluents other than total-cost, timed initial literals,
// preferences, constraints) is rejected with an error naming the construct. Every error carries file:line:col and a context trail; all
// errors of a file are collected (undefined or duplicate names, arity, type mismatches,
// domain name mismatch) before anything is grounded.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"

namespace ts::pddl {

template <typename T> struct ParseOutcome {
    std::optional<T> value;               ///< set when there are no diagnostics
    std::vector<core::Error> diagnostics; ///< every error, in file order
    [[nodiscard]] bool ok() const { return value.has_value() && diagnostics.empty(); }
};

[[nodiscard]] ParseOutcome<Domain> parseDomainAll(std::string_view text, std::string fileName);
[[nodiscard]] ParseOutcome<Problem> parseProblemAll(std::string_view text, std::string fileName,
                                                    const Domain& domain);

/// The error is the first diagnostic, its message saying how many more there are.
[[nodiscard]] core::Result<Domain> parseDomain(std::string_view text, std::string fileName);
[[nodiscard]] core::Result<Problem> parseProblem(std::string_view text, std::string fileName,
                                                 const Domain& domain);

/// Read and parse files (size limit 64 MiB).
[[nodiscard]] core::Result<Domain> parseDomainFile(const std::string& path);
[[nodiscard]] core::Result<Problem> parseProblemFile(const std::string& path, const Domain& domain);

} // namespace ts::pddl
