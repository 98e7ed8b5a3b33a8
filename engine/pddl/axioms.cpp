// SPDX-License-Identifier: Apache-2.0
#include "pddl/axioms.h"

#include <algorithm>

#include "pddl/heuristics.h"

namespace ts::pddl {

std::vector<GroundAction> axiomActions(const GroundTask& task) {
    std::vector<GroundAction> out;
    out.reserve(task.axioms.size() + task.negatedDerived.size());
    for (const auto& ax : task.axioms) {
        GroundAction a;
        a.name = "(axiom " + task.facts[std::size_t(ax.head)] + ")";
        a.pre = ax.body;
        a.add = {ax.head};
        a.cost = 0;
        out.push_back(std::move(a));
    }
    for (const auto& n : task.negatedDerived) {
        GroundAction a;
        a.name = "(axiom " + task.facts[std::size_t(n.fact)] + ")";
        a.add = {n.fact};
        a.cost = 0;
        out.push_back(std::move(a));
    }
    return out;
}

AxiomEvaluator::AxiomEvaluator(const GroundTask& task)
    : axioms_(task.axioms), negated_(task.negatedDerived) {
    if (task.derivedFacts.empty() && task.negatedDerived.empty()) return;
    for (const auto& a : axioms_)
        layers_ = std::max(layers_, a.layer + 1);
    for (const auto& n : negated_)
        layers_ = std::max(layers_, n.layer + 1);
    derivedMask_.assign(wordsFor(task.facts.size()), 0);
    auto mark = [&](FactId f) { derivedMask_[std::size_t(f) >> 6] |= 1ull << (f & 63); };
    for (FactId f : task.derivedFacts)
        mark(f);
    for (const auto& n : negated_)
        mark(n.fact);
    std::stable_sort(axioms_.begin(), axioms_.end(),
                     [](const auto& x, const auto& y) { return x.layer < y.layer; });
    std::stable_sort(negated_.begin(), negated_.end(),
                     [](const auto& x, const auto& y) { return x.layer < y.layer; });
    layerBegin_.assign(std::size_t(layers_) + 1, 0);
    negBegin_.assign(std::size_t(layers_) + 1, 0);
    for (const auto& a : axioms_)
        ++layerBegin_[std::size_t(a.layer) + 1];
    for (const auto& n : negated_)
        ++negBegin_[std::size_t(n.layer) + 1];
    for (std::size_t l = 0; l < std::size_t(layers_); ++l) {
        layerBegin_[l + 1] += layerBegin_[l];
        negBegin_[l + 1] += negBegin_[l];
    }
    // Only the uses inside one layer matter: lower layers are final when a layer starts.
    useBegin_.assign(task.facts.size() + 1, 0);
    for (const auto& a : axioms_)
        for (FactId f : a.body)
            ++useBegin_[std::size_t(f) + 1];
    for (std::size_t f = 0; f < task.facts.size(); ++f)
        useBegin_[f + 1] += useBegin_[f];
    uses_.resize(std::size_t(useBegin_.back()));
    std::vector<std::int32_t> fill(useBegin_.begin(), useBegin_.end() - 1);
    for (std::size_t k = 0; k < axioms_.size(); ++k)
        for (FactId f : axioms_[k].body)
            uses_[std::size_t(fill[std::size_t(f)]++)] = std::int32_t(k);
    missing_.assign(axioms_.size(), 0);
}

void AxiomEvaluator::evaluate(std::uint64_t* state) const {
    if (layers_ == 0) return;
    for (std::size_t w = 0; w < derivedMask_.size(); ++w)
        state[w] &= ~derivedMask_[w];
    auto test = [&](FactId f) { return (state[std::size_t(f) >> 6] >> (f & 63)) & 1u; };
    auto set = [&](FactId f) {
        if (test(f)) return false;
        state[std::size_t(f) >> 6] |= 1ull << (f & 63);
        return true;
    };
    for (std::int32_t l = 0; l < layers_; ++l) {
        queue_.clear();
        // Counted before any head of the layer is set, so that each body fact that becomes
        // true is counted down exactly once, when it leaves the queue.
        const auto begin = std::size_t(layerBegin_[std::size_t(l)]);
        const auto end = std::size_t(layerBegin_[std::size_t(l) + 1]);
        for (std::size_t k = begin; k < end; ++k) {
            std::int32_t missing = 0;
            for (FactId f : axioms_[k].body)
                missing += test(f) ? 0 : 1;
            missing_[k] = missing;
        }
        for (std::size_t k = begin; k < end; ++k)
            if (missing_[k] == 0 && set(axioms_[k].head)) queue_.push_back(axioms_[k].head);
        while (!queue_.empty()) {
            const FactId f = queue_.back();
            queue_.pop_back();
            for (std::int32_t u = useBegin_[std::size_t(f)]; u < useBegin_[std::size_t(f) + 1];
                 ++u) {
                const auto k = std::size_t(uses_[std::size_t(u)]);
                if (axioms_[k].layer != l) continue;
                if (--missing_[k] == 0 && set(axioms_[k].head)) queue_.push_back(axioms_[k].head);
            }
        }
        for (std::int32_t k = negBegin_[std::size_t(l)]; k < negBegin_[std::size_t(l) + 1]; ++k)
            if (!test(negated_[std::size_t(k)].of)) set(negated_[std::size_t(k)].fact);
    }
}

} // namespace ts::pddl
