// SPDX-License-Identifier: Apache-2.0
#pragma once

// Evaluation of the axioms of a GroundTask (derived predicates, task.h) on packed states, as
// Fast Downward's axiom evaluator does it: every derived fact false, then per layer a
// counter-based fixpoint (an axiom fires when its last false body fact becomes true), then
// the layer's negated derived facts set. Linear in the size of the axioms per state.

#include <cstdint>
#include <vector>

#include "pddl/task.h"

namespace ts::pddl {

class AxiomEvaluator {
public:
    explicit AxiomEvaluator(const GroundTask& task);

    [[nodiscard]] bool empty() const { return layers_ == 0; }
    /// Recomputes every derived fact of `state` (a packed state of the task) from its other
    /// facts. Not thread-safe (scratch counters): one evaluator per thread.
    void evaluate(std::uint64_t* state) const;

private:
    std::int32_t layers_ = 0;
    std::vector<std::uint64_t> derivedMask_; ///< per word: the derived and negated derived bits
    std::vector<std::int32_t> layerBegin_;   ///< axioms of layer l: [layerBegin_[l], [l + 1])
    std::vector<std::int32_t> negBegin_;     ///< negated derived facts of layer l, likewise
    std::vector<GroundAxiom> axioms_;
    std::vector<NegatedDerived> negated_;
    std::vector<std::int32_t> useBegin_, uses_; ///< CSR: fact -> axioms with it in the body
    mutable std::vector<std::int32_t> missing_;
    mutable std::vector<FactId> queue_;
};

} // namespace ts::pddl
