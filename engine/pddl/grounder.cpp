// SPDX-License-Identifier: Apache-2.0
#include "pddl/grounder.h"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include "core/stopwatch.h"
#include "pddl/axioms.h"
#include "pddl/heuristics.h"
#include "pddl/normalise.h"
#include "pddl/parser.h"

namespace ts::pddl {
namespace {

/// A ground literal: atom * 2 + (1 if negated).
using Lit = std::int32_t;
constexpr Lit kLitTrue = -1;
constexpr Lit kLitFalse = -2;
constexpr std::size_t kMaxCnfLiterals = 4'000'000;
constexpr std::size_t kMaxDnfTerms = 4096;

struct Cnf {
    bool isFalse = false;
    std::vector<std::vector<Lit>> clauses;
};

struct BaseEffect {
    std::vector<Lit> cond;
    std::vector<std::int32_t> add;
    std::vector<std::int32_t> del;
    std::vector<Lit> litAdd; ///< complement maintenance, as literal codes
    std::vector<Lit> litDel;
};

struct BaseAction {
    std::string name;
    std::vector<Lit> pre;
    std::vector<std::vector<Lit>> clauses;
    std::vector<std::int32_t> add;
    std::vector<std::int32_t> del;
    std::vector<BaseEffect> effects;
    std::vector<Lit> litAdd;
    std::vector<Lit> litDel;
    std::int64_t cost = 1;
    /// Compiled free parameters: (argument, atoms that may hold with their objects).
    std::vector<std::pair<std::int32_t, std::vector<std::pair<std::int32_t, std::int32_t>>>> free;
    std::int32_t axiomLayer = -1; ///< >= 0: a rule of a derived predicate (LAction)
};

void sortUnique(std::vector<std::int32_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

bool contains(const std::vector<std::int32_t>& sorted, std::int32_t x) {
    return std::binary_search(sorted.begin(), sorted.end(), x);
}

class Grounder {
public:
    Grounder(const LTask& t, const core::Deadline& deadline, std::size_t memoryLimitMB)
        : t_(t), deadline_(deadline), memoryLimit_(memoryLimitMB << 20) {}

    core::Result<GroundTask> run() {
        for (const auto& [k, v] : t_.numericInit)
            numericValue_[numericKey(k)] = v;
        const auto nPred = t_.predicates.size();
        initByPred_.resize(nPred);
        reachedByPred_.resize(nPred);
        std::size_t base = 0;
        for (const auto& pr : t_.predicates) {
            predBase_.push_back(base);
            base += std::size_t(pr.arity) * t_.objects.size();
        }
        posIndex_[0].resize(base);
        posIndex_[1].resize(base);
        for (const auto& [pred, args] : t_.init) {
            const std::int32_t id = intern(pred, args.data(), args.size());
            if (!inInit_[std::size_t(id)]) {
                inInit_[std::size_t(id)] = 1;
                initByPred_[std::size_t(pred)].push_back(id);
                indexAtom(0, id);
            }
            reach(id);
        }
        prepareActions();
        if (auto s = fixpoint(); !s) return core::fail(s.error());
        if (auto s = instantiate(); !s) return core::fail(s.error());
        if (auto s = groundGoal(); !s) return core::fail(s.error());
        if (auto s = complements(); !s) return core::fail(s.error());
        return build();
    }

private:
    const LTask& t_;
    const core::Deadline& deadline_;
    std::size_t polls_ = 0;
    bool stopped_ = false;
    std::size_t memoryLimit_ = 0; ///< bytes, 0: none
    /// An estimate of the grounder's own memory (atoms, bindings, ground actions), kept up
    /// to date where they are added.
    std::size_t bytes_ = 0;
    bool outOfMemory_ = false;
    bool tooLarge_ = false;
    std::size_t cnfLiterals_ = 0;

    std::unordered_map<std::string, std::int32_t> atomIndex_;
    std::unordered_map<std::string, std::int64_t> numericValue_; ///< (function, args) -> value
    std::vector<std::int32_t> atomPred_;
    std::vector<std::int32_t> atomArgStart_;
    std::vector<std::int32_t> atomArgs_;
    std::vector<char> inInit_;
    std::vector<char> reached_;
    std::vector<char> processed_;
    std::vector<std::vector<std::int32_t>> initByPred_;
    std::vector<std::vector<std::int32_t>> reachedByPred_; ///< processed atoms
    // Per predicate, argument position and object: the atoms with that object there
    // ([0]: initial atoms, [1]: processed atoms), so joins scan only matching atoms.
    std::vector<std::size_t> predBase_;
    std::vector<std::vector<std::int32_t>> posIndex_[2];
    std::deque<std::int32_t> queue_;
    std::string keyBuf_;

    // Per action: slot membership tables, join triggers, found bindings.
    std::vector<std::vector<std::vector<char>>> slotMember_;
    std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> triggers_; ///< by pred
    /// Per action: the bindings found, flat (paramSlots.size() per entry), their number, and
    /// an open-addressing set over them (entry index + 1, 0 empty). Plain integers, so that
    /// a stopped grounding of millions of bindings frees its memory at once.
    std::vector<std::vector<std::int32_t>> bindings_;
    std::vector<std::size_t> bindingCount_;
    std::vector<std::vector<std::uint32_t>> bindingSet_;
    const std::vector<std::vector<char>>* member_ = nullptr;

    std::vector<BaseAction> actions_;
    std::vector<Lit> goalUnits_;
    std::vector<std::vector<Lit>> goalClauses_;
    std::vector<char> negated_; ///< by atom: a complement fact is needed

    // ---- atoms ----------------------------------------------------------------------
    static std::string numericKey(const std::vector<std::int32_t>& k) {
        return {reinterpret_cast<const char*>(k.data()), k.size() * sizeof(std::int32_t)};
    }
    const std::string& key(std::int32_t pred, const std::int32_t* args, std::size_t n) {
        keyBuf_.assign(reinterpret_cast<const char*>(&pred), sizeof pred);
        keyBuf_.append(reinterpret_cast<const char*>(args), n * sizeof(std::int32_t));
        return keyBuf_;
    }
    std::int32_t find(std::int32_t pred, const std::int32_t* args, std::size_t n) {
        auto it = atomIndex_.find(key(pred, args, n));
        return it == atomIndex_.end() ? -1 : it->second;
    }
    std::int32_t intern(std::int32_t pred, const std::int32_t* args, std::size_t n) {
        auto [it, inserted] = atomIndex_.try_emplace(key(pred, args, n), 0);
        if (!inserted) return it->second;
        const auto id = std::int32_t(atomPred_.size());
        it->second = id;
        bytes_ += 96 + 12 * n; // hash node and key, per-atom arrays, position index
        atomPred_.push_back(pred);
        atomArgStart_.push_back(std::int32_t(atomArgs_.size()));
        atomArgs_.insert(atomArgs_.end(), args, args + n);
        inInit_.push_back(0);
        reached_.push_back(0);
        processed_.push_back(0);
        return id;
    }
    const std::int32_t* argsOf(std::int32_t id) const {
        return atomArgs_.data() + atomArgStart_[std::size_t(id)];
    }
    void reach(std::int32_t id) {
        if (reached_[std::size_t(id)]) return;
        reached_[std::size_t(id)] = 1;
        queue_.push_back(id);
    }
    void indexAtom(int which, std::int32_t id) {
        const auto pred = std::size_t(atomPred_[std::size_t(id)]);
        const auto arity = std::size_t(t_.predicates[pred].arity);
        const std::int32_t* a = argsOf(id);
        for (std::size_t k = 0; k < arity; ++k)
            posIndex_[which][predBase_[pred] + k * t_.objects.size() + std::size_t(a[k])].push_back(
                id);
    }

    /// The smallest list of atoms that can match l under b: static atoms from the initial
    /// state, fluent ones from the processed (reached) atoms.
    const std::vector<std::int32_t>& candidates(const LLit& l, const std::vector<std::int32_t>& b) {
        const auto pred = std::size_t(l.predicate);
        const int which = t_.predicates[pred].isStatic ? 0 : 1;
        const std::vector<std::int32_t>* best =
            which == 0 ? &initByPred_[pred] : &reachedByPred_[pred];
        for (std::size_t k = 0; k < l.args.size(); ++k) {
            const std::int32_t v = value(l.args[k], b);
            if (v < 0) continue;
            const auto& list =
                posIndex_[which][predBase_[pred] + k * t_.objects.size() + std::size_t(v)];
            if (list.size() < best->size()) best = &list;
        }
        return *best;
    }

    /// The deadline and cancel token every 256 calls, the memory estimate every call: the
    /// inner loops (joins, enumerations, one instantiation, one built action) call it.
    bool poll() {
        if ((++polls_ & 255u) == 0 && deadline_.stop()) stopped_ = true;
        if (memoryLimit_ > 0 && bytes_ > memoryLimit_) {
            stopped_ = true;
            outOfMemory_ = true;
        }
        return !stopped_;
    }
    core::Error stopError() const {
        if (deadline_.cancelled()) return {core::ErrorCode::Cancelled, "grounding cancelled"};
        if (outOfMemory_)
            return {core::ErrorCode::Limit,
                    "memory limit of " + std::to_string(memoryLimit_ >> 20) +
                        " MB reached while grounding (" + std::to_string(bindingTotal()) +
                        " action instantiations so far)"};
        return {core::ErrorCode::Limit, "time limit reached while grounding"};
    }
    std::size_t bindingTotal() const {
        std::size_t n = 0;
        for (auto c : bindingCount_)
            n += c;
        return n;
    }

    bool isDerived(std::int32_t atom) const {
        return t_.predicates[std::size_t(atomPred_[std::size_t(atom)])].derivedLayer >= 0;
    }
    std::int32_t layerOf(std::int32_t atom) const {
        return t_.predicates[std::size_t(atomPred_[std::size_t(atom)])].derivedLayer;
    }

    std::string atomName(std::int32_t id) const {
        std::string s = "(" + t_.predicates[std::size_t(atomPred_[std::size_t(id)])].name;
        const auto n = std::size_t(t_.predicates[std::size_t(atomPred_[std::size_t(id)])].arity);
        const std::int32_t* a = argsOf(id);
        for (std::size_t k = 0; k < n; ++k)
            s += " " + t_.objects[std::size_t(a[k])];
        return s + ")";
    }

    // ---- binding helpers ------------------------------------------------------------
    static std::int32_t value(const LTerm& term, const std::vector<std::int32_t>& b) {
        return term.isVar ? b[std::size_t(term.index)] : term.index;
    }

    bool unify(const LLit& l, std::int32_t id, std::vector<std::int32_t>& b) const {
        const std::int32_t* a = argsOf(id);
        for (std::size_t k = 0; k < l.args.size(); ++k) {
            const LTerm& term = l.args[k];
            if (!term.isVar) {
                if (term.index != a[k]) return false;
                continue;
            }
            auto& slot = b[std::size_t(term.index)];
            if (slot < 0) {
                if (!(*member_)[std::size_t(term.index)][std::size_t(a[k])]) return false;
                slot = a[k];
            } else if (slot != a[k]) {
                return false;
            }
        }
        return true;
    }

    std::vector<std::vector<char>>
    membership(const std::vector<std::vector<std::int32_t>>& domains) const {
        std::vector<std::vector<char>> m(domains.size(), std::vector<char>(t_.objects.size(), 0));
        for (std::size_t s = 0; s < domains.size(); ++s)
            for (auto o : domains[s])
                m[s][std::size_t(o)] = 1;
        return m;
    }

    /// Evaluates a literal: kLitTrue, kLitFalse or a literal code. All args must be bound.
    Lit evalLit(const LLit& l, const std::vector<std::int32_t>& b) {
        if (l.predicate < 0) {
            const bool eq = value(l.args[0], b) == value(l.args[1], b);
            return (eq != l.negated) ? kLitTrue : kLitFalse;
        }
        std::int32_t args[32];
        std::vector<std::int32_t> big;
        std::int32_t* p = args;
        if (l.args.size() > 32) {
            big.resize(l.args.size());
            p = big.data();
        }
        for (std::size_t k = 0; k < l.args.size(); ++k)
            p[k] = value(l.args[k], b);
        const std::int32_t id = find(l.predicate, p, l.args.size());
        const bool isStatic = t_.predicates[std::size_t(l.predicate)].isStatic;
        if (id < 0 || !reached_[std::size_t(id)]) return l.negated ? kLitTrue : kLitFalse;
        if (isStatic) return (inInit_[std::size_t(id)] != 0) != l.negated ? kLitTrue : kLitFalse;
        return id * 2 + (l.negated ? 1 : 0);
    }

    /// Static-only check for relaxed reachability: false only when surely false.
    bool relaxedFalse(const LFormula& f, const std::vector<std::int32_t>& b) {
        switch (f.kind) {
        case LFormula::Kind::False: return true;
        case LFormula::Kind::True: return false;
        case LFormula::Kind::Lit: {
            for (const auto& a : f.lit.args)
                if (a.isVar && b[std::size_t(a.index)] < 0) return false;
            if (f.lit.predicate >= 0 && !t_.predicates[std::size_t(f.lit.predicate)].isStatic)
                return false;
            return evalLit(f.lit, b) == kLitFalse;
        }
        case LFormula::Kind::And:
            return std::any_of(f.children.begin(), f.children.end(),
                               [&](const LFormula& c) { return relaxedFalse(c, b); });
        case LFormula::Kind::Or:
            return std::all_of(f.children.begin(), f.children.end(),
                               [&](const LFormula& c) { return relaxedFalse(c, b); });
        default: return false;
        }
    }

    /// Enumerates the unbound slots of `vars`, restricted through positive literals of
    /// `anchors` (static ones always, fluent ones when `fluents`), calling fn for each.
    template <typename Fn>
    void enumerate(const std::vector<std::int32_t>& vars, const std::vector<const LLit*>& anchors,
                   bool fluents, std::vector<std::int32_t>& b,
                   const std::vector<std::vector<std::int32_t>>& domains, Fn&& fn) {
        if (!poll()) return;
        std::int32_t freeVar = -1;
        for (auto v : vars)
            if (b[std::size_t(v)] < 0) {
                freeVar = v;
                break;
            }
        if (freeVar < 0) {
            fn();
            return;
        }
        const LLit* best = nullptr;
        std::size_t bestSize = 0;
        for (const LLit* l : anchors) {
            if (l->negated || l->predicate < 0) continue;
            const bool isStatic = t_.predicates[std::size_t(l->predicate)].isStatic;
            if (!isStatic && !fluents) continue;
            bool touches = false;
            for (const auto& a : l->args)
                if (a.isVar && b[std::size_t(a.index)] < 0 &&
                    std::find(vars.begin(), vars.end(), a.index) != vars.end())
                    touches = true;
            if (!touches) continue;
            const auto& list = candidates(*l, b);
            if (!best || list.size() < bestSize) {
                best = l;
                bestSize = list.size();
            }
        }
        if (best) {
            const auto& list = candidates(*best, b);
            const auto saved = b;
            for (std::size_t i = 0; i < list.size(); ++i) {
                if (unify(*best, list[i], b)) enumerate(vars, anchors, fluents, b, domains, fn);
                b = saved;
                if (stopped_) return;
            }
            return;
        }
        for (auto o : domains[std::size_t(freeVar)]) {
            b[std::size_t(freeVar)] = o;
            enumerate(vars, anchors, fluents, b, domains, fn);
            if (stopped_) break;
        }
        b[std::size_t(freeVar)] = -1;
    }

    static void topLevelLits(const LFormula& f, std::vector<const LLit*>& out) {
        if (f.kind == LFormula::Kind::Lit)
            out.push_back(&f.lit);
        else if (f.kind == LFormula::Kind::And)
            for (const auto& c : f.children)
                if (c.kind == LFormula::Kind::Lit) out.push_back(&c.lit);
    }

    /// Calls fn(atom, object) for every atom of fp.atom's predicate (initial atoms when
    /// `initial`, else processed ones) that matches fp.atom under b in all other arguments.
    template <typename Fn>
    void freeMatches(const LFreeParameter& fp, const std::vector<std::int32_t>& b, bool initial,
                     Fn&& fn) {
        const auto pred = std::size_t(fp.atom.predicate);
        const int which = initial ? 0 : 1;
        const std::vector<std::int32_t>* best =
            initial ? &initByPred_[pred] : &reachedByPred_[pred];
        for (std::size_t k = 0; k < fp.atom.args.size(); ++k) {
            if (std::int32_t(k) == fp.position) continue;
            const std::int32_t v = value(fp.atom.args[k], b);
            if (v < 0) continue;
            const auto& list =
                posIndex_[which][predBase_[pred] + k * t_.objects.size() + std::size_t(v)];
            if (list.size() < best->size()) best = &list;
        }
        for (std::int32_t id : *best) {
            const std::int32_t* args = argsOf(id);
            bool match = true;
            for (std::size_t k = 0; match && k < fp.atom.args.size(); ++k)
                if (std::int32_t(k) != fp.position && args[k] != value(fp.atom.args[k], b))
                    match = false;
            if (match && !fn(id, args[fp.position])) return;
        }
    }

    /// A compiled action needs one instance of each free parameter's atom initially (their
    /// number never changes).
    bool freeParametersHold(const LAction& a, const std::vector<std::int32_t>& b) {
        for (const auto& fp : a.freeParameters) {
            bool any = false;
            freeMatches(fp, b, true, [&](std::int32_t, std::int32_t) {
                any = true;
                return false;
            });
            if (!any) return false;
        }
        return true;
    }

    // ---- relaxed reachability -------------------------------------------------------
    void prepareActions() {
        const auto nA = t_.actions.size();
        slotMember_.resize(nA);
        triggers_.assign(t_.predicates.size(), {});
        bindingCount_.assign(nA, 0);
        bindingSet_.resize(nA);
        bindings_.resize(nA);
        for (std::size_t ai = 0; ai < nA; ++ai) {
            const LAction& a = t_.actions[ai];
            slotMember_[ai] = membership(a.slotDomain);
            for (std::size_t j = 0; j < a.joinAtoms.size(); ++j)
                triggers_[std::size_t(a.joinAtoms[j].predicate)].emplace_back(std::int32_t(ai),
                                                                              std::int32_t(j));
        }
    }

    core::Status fixpoint() {
        for (std::size_t ai = 0; ai < t_.actions.size(); ++ai) {
            const LAction& a = t_.actions[ai];
            if (!a.joinAtoms.empty()) continue;
            member_ = &slotMember_[ai];
            std::vector<std::int32_t> b(a.slotDomain.size(), -1);
            std::vector<char> used;
            join(std::int32_t(ai), used, b);
        }
        while (!queue_.empty()) {
            if (stopped_) return core::fail(stopError());
            const std::int32_t id = queue_.front();
            queue_.pop_front();
            processed_[std::size_t(id)] = 1;
            const auto pred = atomPred_[std::size_t(id)];
            reachedByPred_[std::size_t(pred)].push_back(id);
            indexAtom(1, id);
            for (const auto& [ai, j] : triggers_[std::size_t(pred)]) {
                const LAction& a = t_.actions[std::size_t(ai)];
                member_ = &slotMember_[std::size_t(ai)];
                std::vector<std::int32_t> b(a.slotDomain.size(), -1);
                if (!unify(a.joinAtoms[std::size_t(j)], id, b)) continue;
                std::vector<char> used(a.joinAtoms.size(), 0);
                used[std::size_t(j)] = 1;
                join(ai, used, b);
            }
        }
        if (stopped_) return core::fail(stopError());
        return {};
    }

    void join(std::int32_t ai, std::vector<char>& used, std::vector<std::int32_t>& b) {
        if (!poll()) return;
        const LAction& a = t_.actions[std::size_t(ai)];
        std::int32_t best = -1;
        int bestBound = -1;
        for (std::size_t j = 0; j < a.joinAtoms.size(); ++j) {
            if (used.size() > j && used[j]) continue;
            int bound = 0;
            for (const auto& arg : a.joinAtoms[j].args)
                if (!arg.isVar || b[std::size_t(arg.index)] >= 0) ++bound;
            if (bound > bestBound) {
                best = std::int32_t(j);
                bestBound = bound;
            }
        }
        if (best < 0) {
            std::vector<const LLit*> none;
            enumerate(a.paramSlots, none, false, b, a.slotDomain, [&] { onBinding(ai, b); });
            return;
        }
        const LLit& l = a.joinAtoms[std::size_t(best)];
        if (used.size() < a.joinAtoms.size()) used.resize(a.joinAtoms.size(), 0);
        used[std::size_t(best)] = 1;
        if (bestBound == int(l.args.size())) {
            std::int32_t args[32];
            std::vector<std::int32_t> big(l.args.size() > 32 ? l.args.size() : 0);
            std::int32_t* p = l.args.size() > 32 ? big.data() : args;
            for (std::size_t k = 0; k < l.args.size(); ++k)
                p[k] = value(l.args[k], b);
            const auto id = find(l.predicate, p, l.args.size());
            if (id >= 0 && processed_[std::size_t(id)]) join(ai, used, b);
        } else {
            const auto& list = candidates(l, b);
            const auto saved = b;
            for (std::size_t i = 0; i < list.size(); ++i) {
                if (unify(l, list[i], b)) join(ai, used, b);
                b = saved;
                if (stopped_) break;
            }
        }
        used[std::size_t(best)] = 0;
    }

    /// Records the binding of a's parameter slots in b; false when it was known.
    bool insertBinding(std::int32_t ai, const std::vector<std::int32_t>& b) {
        const LAction& a = t_.actions[std::size_t(ai)];
        const std::size_t width = a.paramSlots.size();
        auto& flat = bindings_[std::size_t(ai)];
        auto& set = bindingSet_[std::size_t(ai)];
        auto& count = bindingCount_[std::size_t(ai)];
        std::uint64_t h = 0x9e3779b97f4a7c15ull;
        for (auto slot : a.paramSlots)
            h = (h ^ std::uint64_t(std::uint32_t(b[std::size_t(slot)]))) * 0xff51afd7ed558ccdull;
        h ^= h >> 29;
        // Growing an array holds the old and the new one at once: refuse a growth that
        // would pass the memory limit.
        auto mayGrow = [&](std::size_t newBytes) {
            if (memoryLimit_ == 0 || bytes_ + newBytes <= memoryLimit_) return true;
            stopped_ = outOfMemory_ = true;
            return false;
        };
        if (flat.size() + width > flat.capacity() &&
            !mayGrow(std::max(flat.capacity() * 2, flat.size() + width) * 4))
            return false;
        if ((count + 1) * 2 > set.size() && !mayGrow(std::max<std::size_t>(16, set.size() * 2) * 4))
            return false;
        if ((count + 1) * 2 > set.size()) {
            // Grow (load at most 1/2) and rehash from the flat entries.
            std::vector<std::uint32_t> bigger(std::max<std::size_t>(16, set.size() * 2), 0);
            const std::size_t mask = bigger.size() - 1;
            for (std::size_t e = 0; e < count; ++e) {
                std::uint64_t g = 0x9e3779b97f4a7c15ull;
                for (std::size_t k = 0; k < width; ++k)
                    g = (g ^ std::uint64_t(std::uint32_t(flat[e * width + k]))) *
                        0xff51afd7ed558ccdull;
                g ^= g >> 29;
                std::size_t i = g & mask;
                while (bigger[i] != 0)
                    i = (i + 1) & mask;
                bigger[i] = std::uint32_t(e + 1);
            }
            bytes_ += (bigger.size() - set.size()) * 4;
            set = std::move(bigger);
        }
        const std::size_t mask = set.size() - 1;
        std::size_t i = h & mask;
        for (; set[i] != 0; i = (i + 1) & mask) {
            const std::size_t e = set[i] - 1;
            bool same = true;
            for (std::size_t k = 0; same && k < width; ++k)
                same = flat[e * width + k] == b[std::size_t(a.paramSlots[k])];
            if (same) return false;
        }
        set[i] = std::uint32_t(count + 1);
        ++count;
        const std::size_t capacity = flat.capacity();
        for (auto slot : a.paramSlots)
            flat.push_back(b[std::size_t(slot)]);
        bytes_ += (flat.capacity() - capacity) * 4; // what the vector really holds
        return true;
    }

    void onBinding(std::int32_t ai, std::vector<std::int32_t>& b) {
        const LAction& a = t_.actions[std::size_t(ai)];
        for (const auto& c : a.checks) {
            if (c.predicate >= 0 && !t_.predicates[std::size_t(c.predicate)].isStatic) continue;
            if (evalLit(c, b) == kLitFalse) return;
        }
        if (!a.freeParameters.empty() && !freeParametersHold(a, b)) return;
        if (!insertBinding(ai, b)) return;
        // Relaxed effects: every add whose condition is not statically false.
        for (const auto& e : a.effects) {
            if (e.adds.empty()) continue;
            std::vector<const LLit*> anchors;
            topLevelLits(e.condition, anchors);
            auto& eb = b;
            enumerate(e.vars, anchors, false, eb, a.slotDomain, [&] {
                if (relaxedFalse(e.condition, eb)) return;
                for (const auto& add : e.adds) {
                    std::int32_t args[32];
                    std::vector<std::int32_t> big(add.args.size() > 32 ? add.args.size() : 0);
                    std::int32_t* p = add.args.size() > 32 ? big.data() : args;
                    for (std::size_t k2 = 0; k2 < add.args.size(); ++k2)
                        p[k2] = value(add.args[k2], eb);
                    reach(intern(add.predicate, p, add.args.size()));
                }
            });
        }
    }

    // ---- ground formulas ------------------------------------------------------------
    void countLiterals(std::size_t n) {
        cnfLiterals_ += n;
        if (cnfLiterals_ > kMaxCnfLiterals) tooLarge_ = true;
    }

    Cnf cnfOr(Cnf a, Cnf b) {
        if (a.isFalse) return b;
        if (b.isFalse) return a;
        if (a.clauses.empty() || b.clauses.empty()) return {};
        Cnf out;
        for (const auto& x : a.clauses)
            for (const auto& y : b.clauses) {
                auto merged = x;
                merged.insert(merged.end(), y.begin(), y.end());
                countLiterals(merged.size());
                out.clauses.push_back(std::move(merged));
                if (tooLarge_) return out;
            }
        return out;
    }

    Cnf toCnf(const LFormula& f, std::vector<std::int32_t>& b,
              const std::vector<std::vector<std::int32_t>>& domains) {
        switch (f.kind) {
        case LFormula::Kind::True: return {};
        case LFormula::Kind::False: return {true, {}};
        case LFormula::Kind::Lit: {
            const Lit l = evalLit(f.lit, b);
            if (l == kLitTrue) return {};
            if (l == kLitFalse) return {true, {}};
            countLiterals(1);
            return {false, {{l}}};
        }
        case LFormula::Kind::And: {
            Cnf out;
            for (const auto& c : f.children) {
                Cnf part = toCnf(c, b, domains);
                if (part.isFalse) return part;
                for (auto& cl : part.clauses)
                    out.clauses.push_back(std::move(cl));
                if (tooLarge_ || stopped_) return out;
            }
            return out;
        }
        case LFormula::Kind::Or: {
            Cnf out{true, {}};
            for (const auto& c : f.children) {
                out = cnfOr(std::move(out), toCnf(c, b, domains));
                if (!out.isFalse && out.clauses.empty()) return out;
                if (tooLarge_ || stopped_) return out;
            }
            return out;
        }
        case LFormula::Kind::Exists: {
            Cnf out{true, {}};
            bool done = false;
            std::vector<const LLit*> anchors;
            topLevelLits(f.children[0], anchors);
            enumerate(f.vars, anchors, true, b, domains, [&] {
                if (done) return;
                out = cnfOr(std::move(out), toCnf(f.children[0], b, domains));
                if ((!out.isFalse && out.clauses.empty()) || tooLarge_) done = true;
            });
            for (auto v : f.vars)
                b[std::size_t(v)] = -1;
            return out;
        }
        case LFormula::Kind::Forall: {
            Cnf out;
            if (f.hasClauses) {
                for (const auto& clause : f.clauses) {
                    if (!forallClause(clause, f.vars, b, domains, out)) return {true, {}};
                    if (tooLarge_ || stopped_) return out;
                }
                return out;
            }
            bool isFalse = false;
            std::vector<const LLit*> none;
            enumerate(f.vars, none, true, b, domains, [&] {
                if (isFalse || tooLarge_) return;
                Cnf part = toCnf(f.children[0], b, domains);
                if (part.isFalse) isFalse = true;
                for (auto& cl : part.clauses)
                    out.clauses.push_back(std::move(cl));
            });
            for (auto v : f.vars)
                b[std::size_t(v)] = -1;
            if (isFalse) return {true, {}};
            return out;
        }
        }
        return {};
    }

    /// Adds f's clauses to (units, clauses) without building intermediate CNFs for the
    /// common conjunctive case. Returns false when f is false.
    bool addCnf(const LFormula& f, std::vector<std::int32_t>& b,
                const std::vector<std::vector<std::int32_t>>& domains, std::vector<Lit>& units,
                std::vector<std::vector<Lit>>& clauses) {
        switch (f.kind) {
        case LFormula::Kind::True: return true;
        case LFormula::Kind::False: return false;
        case LFormula::Kind::Lit: {
            const Lit l = evalLit(f.lit, b);
            if (l == kLitFalse) return false;
            if (l != kLitTrue) units.push_back(l);
            return true;
        }
        case LFormula::Kind::And:
            for (const auto& c : f.children)
                if (!addCnf(c, b, domains, units, clauses)) return false;
            return true;
        case LFormula::Kind::Forall:
            if (f.hasClauses) {
                Cnf out;
                for (const auto& clause : f.clauses)
                    if (!forallClause(clause, f.vars, b, domains, out)) return false;
                for (auto& c : out.clauses) {
                    if (c.size() == 1)
                        units.push_back(c[0]);
                    else
                        clauses.push_back(std::move(c));
                }
                return true;
            }
            [[fallthrough]];
        default: {
            Cnf c = toCnf(f, b, domains);
            if (c.isFalse) return false;
            for (auto& cl : c.clauses) {
                if (cl.size() == 1)
                    units.push_back(cl[0]);
                else
                    clauses.push_back(std::move(cl));
            }
            return true;
        }
        }
    }

    /// One clause of a forall body, instantiated only where it can be false: through its
    /// negative literal with the fewest possible facts (all other instantiations satisfy
    /// that literal by the closed world). Returns false when some instance is false.
    bool forallClause(const std::vector<LLit>& clause, const std::vector<std::int32_t>& vars,
                      std::vector<std::int32_t>& b,
                      const std::vector<std::vector<std::int32_t>>& domains, Cnf& out) {
        auto mentionsVars = [&](const LLit& l) {
            for (const auto& a : l.args)
                if (a.isVar && std::find(vars.begin(), vars.end(), a.index) != vars.end())
                    return true;
            return false;
        };
        std::vector<Lit> common;
        std::vector<const LLit*> varying;
        for (const auto& l : clause) {
            if (mentionsVars(l)) {
                varying.push_back(&l);
                continue;
            }
            const Lit v = evalLit(l, b);
            if (v == kLitTrue) return true; // the clause holds for every instance
            if (v != kLitFalse) common.push_back(v);
        }
        const LLit* anchor = nullptr;
        std::size_t anchorSize = 0;
        for (const LLit* l : varying) {
            if (!l->negated || l->predicate < 0) continue;
            const bool isStatic = t_.predicates[std::size_t(l->predicate)].isStatic;
            (void)isStatic;
            const auto& list = candidates(*l, b);
            if (!anchor || list.size() < anchorSize) {
                anchor = l;
                anchorSize = list.size();
            }
        }
        bool ok = true;
        auto emit = [&] {
            if (!ok || tooLarge_) return;
            std::vector<Lit> ground = common;
            for (const LLit* l : varying) {
                const Lit v = evalLit(*l, b);
                if (v == kLitTrue) return;
                if (v != kLitFalse) ground.push_back(v);
            }
            if (ground.empty()) {
                ok = false;
                return;
            }
            countLiterals(ground.size());
            out.clauses.push_back(std::move(ground));
        };
        if (anchor) {
            // The anchor's negation makes it a positive enumeration source.
            LLit positive = *anchor;
            positive.negated = false;
            std::vector<const LLit*> anchors{&positive};
            enumerate(vars, anchors, true, b, domains, emit);
        } else {
            std::vector<const LLit*> none;
            enumerate(vars, none, true, b, domains, emit);
        }
        for (auto v : vars)
            b[std::size_t(v)] = -1;
        return ok;
    }

    /// Clause simplification: units into `units`, tautologies and satisfied clauses
    /// dropped, false literals removed. Returns false when contradictory.
    static bool simplifyUnits(std::vector<Lit>& units, std::vector<std::vector<Lit>>& clauses) {
        std::sort(units.begin(), units.end());
        units.erase(std::unique(units.begin(), units.end()), units.end());
        for (std::size_t i = 0; i + 1 < units.size(); ++i)
            if ((units[i] & 1) == 0 && units[i + 1] == units[i] + 1) return false;
        if (clauses.empty()) return true;
        Cnf cnf;
        cnf.clauses = std::move(clauses);
        for (Lit l : units)
            cnf.clauses.push_back({l});
        return simplify(cnf, units, clauses);
    }

    static bool simplify(Cnf& cnf, std::vector<Lit>& units, std::vector<std::vector<Lit>>& rest) {
        std::unordered_set<Lit> unitSet;
        std::vector<std::vector<Lit>> clauses = std::move(cnf.clauses);
        for (auto& c : clauses) {
            std::sort(c.begin(), c.end());
            c.erase(std::unique(c.begin(), c.end()), c.end());
        }
        bool changed = true;
        while (changed) {
            changed = false;
            std::vector<std::vector<Lit>> next;
            for (auto& c : clauses) {
                bool satisfied = false;
                std::vector<Lit> kept;
                for (std::size_t i = 0; i < c.size(); ++i) {
                    const Lit l = c[i];
                    if (unitSet.contains(l))
                        satisfied = true;
                    else if (unitSet.contains(l ^ 1))
                        continue;
                    else
                        kept.push_back(l);
                    if (i + 1 < c.size() && (c[i + 1] == (l ^ 1)) && (l & 1) == 0) satisfied = true;
                }
                if (satisfied) continue;
                if (kept.empty()) return false;
                if (kept.size() == 1) {
                    if (unitSet.contains(kept[0] ^ 1)) return false;
                    if (unitSet.insert(kept[0]).second) changed = true;
                    continue;
                }
                next.push_back(std::move(kept));
            }
            clauses = std::move(next);
        }
        units.assign(unitSet.begin(), unitSet.end());
        std::sort(units.begin(), units.end());
        std::sort(clauses.begin(), clauses.end());
        clauses.erase(std::unique(clauses.begin(), clauses.end()), clauses.end());
        rest = std::move(clauses);
        return true;
    }

    /// CNF → DNF terms (for effect conditions). Empty result: false.
    bool toDnf(const std::vector<Lit>& units, const std::vector<std::vector<Lit>>& clauses,
               std::vector<std::vector<Lit>>& terms) {
        terms = {units};
        for (const auto& c : clauses) {
            std::vector<std::vector<Lit>> next;
            for (const auto& t : terms)
                for (Lit l : c) {
                    if (std::find(t.begin(), t.end(), l ^ 1) != t.end()) continue;
                    auto n = t;
                    if (std::find(n.begin(), n.end(), l) == n.end()) n.push_back(l);
                    next.push_back(std::move(n));
                    if (next.size() > kMaxDnfTerms) return false;
                }
            terms = std::move(next);
        }
        for (auto& t : terms)
            std::sort(t.begin(), t.end());
        return true;
    }

    // ---- instantiation --------------------------------------------------------------
    core::Status instantiate() {
        for (std::size_t ai = 0; ai < t_.actions.size(); ++ai) {
            const LAction& a = t_.actions[ai];
            member_ = &slotMember_[ai];
            const std::size_t width = a.paramSlots.size();
            const auto& flat = bindings_[ai];
            const std::size_t count = bindingCount_[ai];
            for (std::size_t bi = 0; bi < count; ++bi) {
                if (!poll()) return core::fail(stopError());
                std::vector<std::int32_t> b(a.slotDomain.size(), -1);
                for (std::size_t k = 0; k < width; ++k)
                    b[std::size_t(a.paramSlots[k])] = flat[bi * width + k];
                auto s = instantiateOne(a, b);
                if (!s) return s;
                if (stopped_) return core::fail(stopError());
                if (tooLarge_)
                    return core::fail(core::Error{core::ErrorCode::Limit,
                                                  "the precondition of action '" + a.name +
                                                      "' is too large in clause form"});
            }
        }
        return {};
    }

    core::Status instantiateOne(const LAction& a, std::vector<std::int32_t>& b) {
        BaseAction g;
        g.axiomLayer = a.axiomLayer;
        if (!addCnf(a.pre, b, a.slotDomain, g.pre, g.clauses) || tooLarge_ || stopped_) return {};
        if (!simplifyUnits(g.pre, g.clauses)) return {};
        g.name = "(" + a.name;
        for (std::int32_t k = 0; k < a.visibleParams; ++k) {
            // Slots 0 .. visibleParams-1 are the PDDL parameters.
            const std::int32_t v = b[std::size_t(k)];
            if (v >= 0) {
                g.name += " " + t_.objects[std::size_t(v)];
                continue;
            }
            for (const auto& fp : a.freeParameters)
                if (fp.slot == k) g.name += " " + fp.variable;
        }
        g.name += ")";
        for (const auto& fp : a.freeParameters) {
            std::vector<std::pair<std::int32_t, std::int32_t>> choices;
            freeMatches(fp, b, false, [&](std::int32_t id, std::int32_t object) {
                choices.emplace_back(id, object);
                return true;
            });
            g.free.emplace_back(fp.slot, std::move(choices));
        }
        if (a.axiomLayer >= 0) {
            g.cost = 0;
        } else if (t_.metric) {
            g.cost = a.costConstant;
            for (const auto& term : a.costTerms) {
                std::vector<std::int32_t> k{term.function};
                for (const auto& arg : term.args)
                    k.push_back(value(arg, b));
                auto it = numericValue_.find(numericKey(k));
                if (it == numericValue_.end()) {
                    std::string fn = "(" + t_.functions[std::size_t(term.function)];
                    for (std::size_t i = 1; i < k.size(); ++i)
                        fn += " " + t_.objects[std::size_t(k[i])];
                    fn += ")";
                    return core::fail(core::badInput("action " + g.name + " costs " + fn +
                                                     ", which has no value in :init"));
                }
                g.cost += it->second;
            }
        } else {
            g.cost = 1;
        }
        for (const auto& e : a.effects) {
            if (e.vars.empty() && e.condition.kind == LFormula::Kind::True) {
                for (const auto& l : e.adds) {
                    const Lit v = evalLit(l, b);
                    if (v >= 0) g.add.push_back(v / 2);
                }
                for (const auto& l : e.dels) {
                    const Lit v = evalLit(l, b);
                    if (v >= 0) g.del.push_back(v / 2);
                }
                continue;
            }
            std::vector<const LLit*> anchors;
            topLevelLits(e.condition, anchors);
            auto& eb = b;
            enumerate(e.vars, anchors, true, eb, a.slotDomain, [&] {
                Cnf cond = toCnf(e.condition, eb, a.slotDomain);
                if (cond.isFalse) return;
                std::vector<Lit> units;
                std::vector<std::vector<Lit>> clauses;
                if (!simplify(cond, units, clauses)) return;
                std::vector<std::vector<Lit>> terms;
                if (!toDnf(units, clauses, terms)) {
                    tooLarge_ = true;
                    return;
                }
                std::vector<std::int32_t> adds;
                std::vector<std::int32_t> dels;
                for (const auto& l : e.adds) {
                    const Lit v = evalLit(l, eb);
                    if (v >= 0) adds.push_back(v / 2);
                }
                for (const auto& l : e.dels) {
                    const Lit v = evalLit(l, eb);
                    if (v >= 0) dels.push_back(v / 2);
                }
                if (adds.empty() && dels.empty()) return;
                for (auto& term : terms) {
                    if (term.empty()) {
                        g.add.insert(g.add.end(), adds.begin(), adds.end());
                        g.del.insert(g.del.end(), dels.begin(), dels.end());
                    } else {
                        g.effects.push_back({std::move(term), adds, dels, {}, {}});
                    }
                }
            });
            if (stopped_ || tooLarge_) return {};
        }
        sortUnique(g.add);
        sortUnique(g.del);
        // Add after delete: an unconditional add wins over any delete of the same fact.
        std::erase_if(g.del, [&](std::int32_t x) { return contains(g.add, x); });
        std::vector<BaseEffect> effects;
        for (auto& e : g.effects) {
            sortUnique(e.add);
            sortUnique(e.del);
            std::erase_if(e.add, [&](std::int32_t x) { return contains(g.add, x); });
            std::erase_if(e.del, [&](std::int32_t x) { return contains(g.add, x); });
            // A condition already implied by the precondition is dropped from the condition.
            std::erase_if(e.cond,
                          [&](Lit l) { return std::binary_search(g.pre.begin(), g.pre.end(), l); });
            const bool impossible = std::any_of(e.cond.begin(), e.cond.end(), [&](Lit l) {
                return std::binary_search(g.pre.begin(), g.pre.end(), l ^ 1);
            });
            if (impossible || (e.add.empty() && e.del.empty())) continue;
            if (e.cond.empty()) {
                for (auto x : e.del)
                    if (!contains(g.add, x)) g.del.push_back(x);
                for (auto x : e.add)
                    g.add.push_back(x);
                sortUnique(g.add);
                sortUnique(g.del);
                std::erase_if(g.del, [&](std::int32_t x) { return contains(g.add, x); });
                continue;
            }
            effects.push_back(std::move(e));
        }
        g.effects = std::move(effects);
        // Deleting a fact the precondition requires false changes nothing.
        std::erase_if(g.del, [&](std::int32_t x) {
            return std::binary_search(g.pre.begin(), g.pre.end(), x * 2 + 1);
        });
        if (g.add.empty() && g.del.empty() && g.effects.empty()) return {};
        bytes_ += sizeof(BaseAction) + g.name.capacity() +
                  4 * (g.pre.size() + g.add.size() + g.del.size()) + g.clauses.size() * 40 +
                  g.effects.size() * (sizeof(BaseEffect) + 16);
        actions_.push_back(std::move(g));
        return {};
    }

    core::Status groundGoal() {
        auto member = membership(t_.goalSlotDomain);
        member_ = &member;
        std::vector<std::int32_t> b(t_.goalSlotDomain.size(), -1);
        Cnf goal = toCnf(t_.goal, b, t_.goalSlotDomain);
        if (stopped_) return core::fail(stopError());
        if (tooLarge_)
            return core::fail(
                core::Error{core::ErrorCode::Limit, "the goal is too large in clause form"});
        if (goal.isFalse || !simplify(goal, goalUnits_, goalClauses_))
            return core::fail(core::Error{core::ErrorCode::Unsolvable,
                                          "the goal is unreachable (false under relaxed "
                                          "reachability of the initial state)"});
        return {};
    }

    // ---- complementary facts ----------------------------------------------------------
    core::Status complements() {
        negated_.assign(atomPred_.size(), 0);
        std::vector<std::int32_t> work;
        auto need = [&](Lit l) {
            if ((l & 1) && !negated_[std::size_t(l / 2)]) {
                negated_[std::size_t(l / 2)] = 1;
                work.push_back(l / 2);
            }
        };
        for (const auto& g : actions_) {
            for (Lit l : g.pre)
                need(l);
            for (const auto& c : g.clauses)
                for (Lit l : c)
                    need(l);
            for (const auto& e : g.effects)
                for (Lit l : e.cond)
                    need(l);
        }
        for (Lit l : goalUnits_)
            need(l);
        for (const auto& c : goalClauses_)
            for (Lit l : c)
                need(l);

        // Which actions touch which atom.
        std::unordered_map<std::int32_t, std::vector<std::int32_t>> touching;
        for (std::size_t ai = 0; ai < actions_.size(); ++ai) {
            if (!poll()) return core::fail(stopError());
            const auto& g = actions_[ai];
            if (g.axiomLayer >= 0) continue;
            auto mark = [&](std::int32_t x) {
                auto& v = touching[x];
                if (v.empty() || v.back() != std::int32_t(ai)) v.push_back(std::int32_t(ai));
            };
            for (auto x : g.add)
                mark(x);
            for (auto x : g.del)
                mark(x);
            for (const auto& e : g.effects) {
                for (auto x : e.add)
                    mark(x);
                for (auto x : e.del)
                    mark(x);
            }
        }
        while (!work.empty()) {
            if (!poll()) return core::fail(stopError());
            const std::int32_t x = work.back();
            work.pop_back();
            if (isDerived(x)) continue; // set by the axiom evaluator
            auto it = touching.find(x);
            if (it == touching.end()) continue;
            const Lit notX = x * 2 + 1;
            for (auto ai : it->second) {
                if (!poll()) return core::fail(stopError());
                BaseAction& g = actions_[std::size_t(ai)];
                std::vector<std::vector<Lit>> addConds;
                std::vector<std::vector<Lit>> delConds;
                bool unconditionalAdd = contains(g.add, x);
                if (unconditionalAdd) addConds.push_back({});
                if (contains(g.del, x)) delConds.push_back({});
                const std::size_t nEffects = g.effects.size();
                for (std::size_t k = 0; k < nEffects; ++k) {
                    const auto& e = g.effects[k];
                    if (contains(e.add, x)) addConds.push_back(e.cond);
                    if (contains(e.del, x)) delConds.push_back(e.cond);
                }
                for (const auto& c : addConds) {
                    if (c.empty())
                        g.litDel.push_back(notX);
                    else
                        g.effects.push_back({c, {}, {}, {}, {notX}});
                }
                if (unconditionalAdd || delConds.empty()) continue;
                // not-x becomes true when some delete fires and no add does.
                std::vector<std::vector<Lit>> noAdd{{}};
                for (const auto& c : addConds) {
                    std::vector<std::vector<Lit>> next;
                    for (const auto& term : noAdd)
                        for (Lit l : c) {
                            const Lit neg = l ^ 1;
                            if (std::find(term.begin(), term.end(), l) != term.end()) continue;
                            auto n = term;
                            if (std::find(n.begin(), n.end(), neg) == n.end()) n.push_back(neg);
                            next.push_back(std::move(n));
                            if (next.size() > kMaxDnfTerms)
                                return core::fail(core::Error{core::ErrorCode::Limit,
                                                              "conditional effects of " + g.name +
                                                                  " are too complex"});
                        }
                    noAdd = std::move(next);
                }
                for (const auto& d : delConds)
                    for (const auto& term : noAdd) {
                        std::vector<Lit> cond = d;
                        bool contradictory = false;
                        for (Lit l : term) {
                            if (std::find(cond.begin(), cond.end(), l ^ 1) != cond.end())
                                contradictory = true;
                            if (std::find(cond.begin(), cond.end(), l) == cond.end())
                                cond.push_back(l);
                        }
                        if (contradictory) continue;
                        std::sort(cond.begin(), cond.end());
                        if (cond.empty()) {
                            g.litAdd.push_back(notX);
                        } else {
                            for (Lit l : cond)
                                need(l);
                            g.effects.push_back({cond, {}, {}, {notX}, {}});
                        }
                    }
            }
        }
        return {};
    }

    // ---- output -----------------------------------------------------------------------
    core::Result<GroundTask> build() {
        GroundTask task;
        std::vector<FactId> factOf(atomPred_.size() * 2, -1);
        auto fact = [&](Lit l) -> FactId {
            auto& f = factOf[std::size_t(l)];
            if (f < 0) {
                f = FactId(task.facts.size());
                const std::string name = atomName(l / 2);
                task.facts.push_back((l & 1) ? "(not " + name + ")" : name);
            }
            return f;
        };
        auto sortInPlace = [](std::vector<FactId>& v) {
            std::sort(v.begin(), v.end());
            v.erase(std::unique(v.begin(), v.end()), v.end());
        };
        task.actions.reserve(actions_.size());
        bool anyCost = false;
        for (auto& g : actions_) {
            if (!poll()) return core::fail(stopError());
            if (g.axiomLayer >= 0) {
                // A rule's body in disjunctive form: one axiom per term.
                std::vector<std::vector<Lit>> terms;
                if (!toDnf(g.pre, g.clauses, terms))
                    return core::fail(core::Error{core::ErrorCode::Limit,
                                                  "the condition of derived predicate rule " +
                                                      g.name + " is too large"});
                for (const auto& x : g.add)
                    for (const auto& term : terms) {
                        GroundAxiom ax;
                        for (Lit l : term)
                            ax.body.push_back(fact(l));
                        sortInPlace(ax.body);
                        ax.head = fact(x * 2);
                        ax.layer = g.axiomLayer;
                        task.axioms.push_back(std::move(ax));
                    }
                g = BaseAction{};
                continue;
            }
            GroundAction a;
            a.name = std::move(g.name);
            for (Lit l : g.pre)
                a.pre.push_back(fact(l));
            for (const auto& c : g.clauses) {
                std::vector<FactId> cl;
                for (Lit l : c)
                    cl.push_back(fact(l));
                sortInPlace(cl);
                a.clauses.push_back(std::move(cl));
            }
            for (auto x : g.add)
                a.add.push_back(fact(x * 2));
            for (auto x : g.del)
                a.del.push_back(fact(x * 2));
            for (Lit l : g.litAdd)
                a.add.push_back(fact(l));
            for (Lit l : g.litDel)
                a.del.push_back(fact(l));
            // Merge effects with equal conditions.
            std::map<std::vector<FactId>, std::size_t> byCond;
            for (const auto& e : g.effects) {
                if (g.effects.size() == 1) {
                    ConditionalEffect ce;
                    for (Lit l : e.cond)
                        ce.condition.push_back(fact(l));
                    sortInPlace(ce.condition);
                    for (auto x : e.add)
                        ce.add.push_back(fact(x * 2));
                    for (auto x : e.del)
                        ce.del.push_back(fact(x * 2));
                    for (Lit l : e.litAdd)
                        ce.add.push_back(fact(l));
                    for (Lit l : e.litDel)
                        ce.del.push_back(fact(l));
                    a.effects.push_back(std::move(ce));
                    break;
                }
                std::vector<FactId> cond;
                for (Lit l : e.cond)
                    cond.push_back(fact(l));
                sortInPlace(cond);
                auto [it, inserted] = byCond.try_emplace(cond, a.effects.size());
                if (inserted) a.effects.push_back({cond, {}, {}});
                auto& ce = a.effects[it->second];
                for (auto x : e.add)
                    ce.add.push_back(fact(x * 2));
                for (auto x : e.del)
                    ce.del.push_back(fact(x * 2));
                for (Lit l : e.litAdd)
                    ce.add.push_back(fact(l));
                for (Lit l : e.litDel)
                    ce.del.push_back(fact(l));
            }
            sortInPlace(a.pre);
            sortInPlace(a.add);
            sortInPlace(a.del);
            for (auto& ce : a.effects) {
                sortInPlace(ce.add);
                sortInPlace(ce.del);
            }
            a.cost = g.cost;
            if (a.cost != 1) anyCost = true;
            for (const auto& [argument, choices] : g.free) {
                FreeParameter fp;
                fp.argument = argument;
                for (const auto& [atom, object] : choices)
                    if (factOf[std::size_t(atom) * 2] >= 0)
                        fp.choices.emplace_back(factOf[std::size_t(atom) * 2],
                                                t_.objects[std::size_t(object)]);
                a.freeParameters.push_back(std::move(fp));
            }
            task.actions.push_back(std::move(a));
            g = BaseAction{}; // release as we go: keeps the peak memory down
        }
        for (Lit l : goalUnits_)
            task.goal.push_back(fact(l));
        sortInPlace(task.goal);
        for (const auto& c : goalClauses_) {
            std::vector<FactId> cl;
            for (Lit l : c)
                cl.push_back(fact(l));
            sortInPlace(cl);
            task.goalClauses.push_back(std::move(cl));
        }
        for (std::size_t l = 0; l < factOf.size(); ++l) {
            if (factOf[l] < 0) continue;
            const auto atom = std::int32_t(l / 2);
            if (isDerived(atom)) {
                if (l & 1)
                    task.negatedDerived.push_back({factOf[l], fact(Lit(l) - 1), layerOf(atom)});
                else
                    task.derivedFacts.push_back(factOf[l]);
                continue;
            }
            const bool trueInit = inInit_[l / 2] != 0;
            if ((l & 1) ? !trueInit : trueInit) task.init.push_back(factOf[l]);
        }
        sortInPlace(task.init);
        if (!task.axioms.empty() || !task.negatedDerived.empty()) {
            // A negation's fact may have been created just above.
            for (const auto& n : task.negatedDerived)
                if (std::find(task.derivedFacts.begin(), task.derivedFacts.end(), n.of) ==
                    task.derivedFacts.end())
                    task.derivedFacts.push_back(n.of);
            sortInPlace(task.derivedFacts);
            std::stable_sort(task.axioms.begin(), task.axioms.end(),
                             [](const auto& x, const auto& y) { return x.layer < y.layer; });
            std::stable_sort(task.negatedDerived.begin(), task.negatedDerived.end(),
                             [](const auto& x, const auto& y) { return x.layer < y.layer; });
            // The initial state holds the axioms' fixpoint, as every state does.
            std::vector<std::uint64_t> packed = packState(task.init, task.facts.size());
            AxiomEvaluator(task).evaluate(packed.data());
            task.init.clear();
            for (std::size_t f = 0; f < task.facts.size(); ++f)
                if ((packed[f >> 6] >> (f & 63)) & 1u) task.init.push_back(FactId(f));
        }
        task.unitCost = !t_.metric || !anyCost;
        if (task.unitCost)
            for (auto& a : task.actions)
                a.cost = 1;
        task.stats.actions = task.actions.size();
        task.stats.facts = task.facts.size();
        return task;
    }
};

} // namespace

core::Result<GroundTask> ground(const Domain& domain, const Problem& problem,
                                const core::Deadline& deadline) {
    return ground(domain, problem, deadline, GroundOptions{});
}

core::Result<GroundTask> ground(const Domain& domain, const Problem& problem,
                                const core::Deadline& deadline, const GroundOptions& options) {
    core::Stopwatch watch;
    NormaliseOptions normaliseOptions;
    normaliseOptions.compileFreeParameters = options.compileFreeParameters;
    auto lifted = normalise(domain, problem, normaliseOptions);
    if (!lifted) return core::fail(lifted.error());
    auto lt = std::make_unique<LTask>(std::move(*lifted));
    auto grounder = std::make_unique<Grounder>(*lt, deadline, options.memoryLimitMB);
    auto task = grounder->run();
    if (task) {
        task->stats.seconds = watch.seconds();
    } else if (task.error().code == core::ErrorCode::Limit ||
               task.error().code == core::ErrorCode::Cancelled) {
        // A stopped grounding may hold millions of small allocations: freeing them takes
        // tenths of a second, which the caller's limit should not pay. They go on another
        // thread (grounder first: it refers to the lifted task).
        std::thread([g = std::move(grounder), l = std::move(lt)]() mutable {
            g.reset();
            l.reset();
        }).detach();
    }
    return task;
}

core::Result<GroundTask> groundFiles(const std::string& domainPath,
                                     const std::string& problemPath) {
    auto domain = parseDomainFile(domainPath);
    if (!domain) return core::fail(domain.error());
    auto problem = parseProblemFile(problemPath, *domain);
    if (!problem) return core::fail(problem.error());
    return ground(*domain, *problem);
}

std::string describe(const GroundTask& task) {
    std::ostringstream out;
    auto list = [&](const std::vector<FactId>& v) {
        std::string s;
        for (auto f : v)
            s += (s.empty() ? "" : " ") + task.facts[std::size_t(f)];
        return s;
    };
    out << "facts " << task.facts.size() << ", actions " << task.actions.size()
        << (task.unitCost ? ", unit cost\n" : ", general cost\n");
    out << "init: " << list(task.init) << "\n";
    out << "goal: " << list(task.goal) << "\n";
    for (const auto& c : task.goalClauses)
        out << "goal clause: " << list(c) << "\n";
    for (const auto& a : task.actions) {
        out << a.name << " cost " << a.cost << "\n  pre: " << list(a.pre) << "\n";
        for (const auto& c : a.clauses)
            out << "  or: " << list(c) << "\n";
        out << "  add: " << list(a.add) << "\n  del: " << list(a.del) << "\n";
        for (const auto& e : a.effects)
            out << "  when " << list(e.condition) << ": add " << list(e.add) << " del "
                << list(e.del) << "\n";
    }
    for (const auto& ax : task.axioms)
        out << "axiom layer " << ax.layer << ": " << task.facts[std::size_t(ax.head)] << " :- "
            << list(ax.body) << "\n";
    return out.str();
}

} // namespace ts::pddl
