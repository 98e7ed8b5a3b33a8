// SPDX-License-Identifier: Apache-2.0
#include "pddl/normalise.h"

#include <algorithm>
#include <map>
#include <unordered_set>

namespace ts::pddl {
namespace {

constexpr std::size_t kMaxLiftedClauses = 256;
constexpr std::size_t kMaxSplitCopies = 64;

class Normaliser {
public:
    Normaliser(const Domain& d, const Problem& p, const NormaliseOptions& o)
        : d_(d), p_(p), options_(o) {}

    core::Result<LTask> run() {
        LTask t;
        // Objects: constants first, then problem objects.
        std::unordered_map<std::string, std::vector<std::string>> declared;
        auto addObject = [&](const TypedName& o) {
            if (t.objectIndex.contains(o.name)) return;
            t.objectIndex[o.name] = std::int32_t(t.objects.size());
            t.objects.push_back(o.name);
            declared[o.name] = o.types;
        };
        for (const auto& c : d_.constants)
            addObject(c);
        for (const auto& o : p_.objects)
            addObject(o);

        // Ancestors of every type, then the objects of every type.
        std::unordered_map<std::string, std::unordered_set<std::string>> ancestors;
        auto ancestorsOf = [&](const std::string& type) -> const std::unordered_set<std::string>& {
            auto it = ancestors.find(type);
            if (it != ancestors.end()) return it->second;
            std::unordered_set<std::string> anc{type, "object"};
            std::vector<std::string> frontier{type};
            while (!frontier.empty()) {
                std::string x = frontier.back();
                frontier.pop_back();
                for (const auto& decl : d_.types)
                    if (decl.name == x)
                        for (const auto& parent : decl.parents)
                            if (anc.insert(parent).second) frontier.push_back(parent);
            }
            return ancestors.emplace(type, std::move(anc)).first->second;
        };
        for (std::int32_t i = 0; i < std::int32_t(t.objects.size()); ++i)
            for (const auto& type : declared[t.objects[std::size_t(i)]])
                for (const auto& a : ancestorsOf(type))
                    typeObjects_[a].push_back(i);
        for (auto& [name, list] : typeObjects_) {
            std::sort(list.begin(), list.end());
            list.erase(std::unique(list.begin(), list.end()), list.end());
        }
        objectIndex_ = &t.objectIndex;

        for (const auto& pr : d_.predicates) {
            predIndex_[pr.name] = std::int32_t(t.predicates.size());
            t.predicates.push_back({pr.name, std::int32_t(pr.params.size()), true});
        }
        for (const auto& f : d_.functions) {
            funcIndex_[f.name] = std::int32_t(t.functions.size());
            t.functions.push_back(f.name);
        }
        for (const auto& a : d_.actions)
            markFluents(a.effect, t);

        for (std::size_t i = 0; i < d_.actions.size(); ++i)
            for (auto& a : actions(d_.actions[i], std::int32_t(i)))
                t.actions.push_back(std::move(a));
        std::vector<LAction> rules;
        if (!d_.axioms.empty()) {
            auto strata = stratify(d_, d_.fileName);
            if (!strata) return core::fail(strata.error());
            for (const auto& [name, layer] : *strata) {
                auto& pred = t.predicates[std::size_t(predIndex_.at(name))];
                pred.isStatic = false;
                pred.derivedLayer = layer;
            }
            // A rule is an action whose precondition is the body and whose effect is the head.
            for (const auto& ax : d_.axioms) {
                Action rule;
                rule.name = "derive-" + ax.predicate;
                rule.params = ax.params;
                rule.hasPrecondition = true;
                rule.precondition = ax.body;
                rule.hasEffect = true;
                rule.effect.kind = Effect::Kind::Add;
                rule.effect.atom.predicate = ax.predicate;
                for (const auto& p : ax.params)
                    rule.effect.atom.args.push_back(Term{p.name, p.pos});
                for (auto& a : actions(rule, -1)) {
                    a.axiomLayer = strata->at(ax.predicate);
                    rules.push_back(std::move(a));
                }
            }
        }

        for (const auto& atom : p_.init) {
            std::vector<std::int32_t> args;
            for (const auto& term : atom.args)
                args.push_back(t.objectIndex.at(term.name));
            t.init.emplace_back(predIndex_.at(atom.predicate), std::move(args));
        }
        for (const auto& nf : p_.numericInit) {
            if (nf.function.predicate == "total-cost") continue;
            auto it = funcIndex_.find(nf.function.predicate);
            if (it == funcIndex_.end()) continue;
            std::vector<std::int32_t> key{it->second};
            for (const auto& term : nf.function.args)
                key.push_back(t.objectIndex.at(term.name));
            t.numericInit.emplace_back(std::move(key), nf.value);
        }
        t.metric = p_.minimizeTotalCost;
        if (options_.compileFreeParameters) compileFreeParameters(t);
        for (auto& r : rules)
            t.actions.push_back(std::move(r));

        slotDomain_.clear();
        scope_.clear();
        t.goal = p_.hasGoal ? nnf(p_.goal, false) : LFormula{};
        t.goalSlotDomain = slotDomain_;
        return t;
    }

private:
    const Domain& d_;
    const Problem& p_;
    NormaliseOptions options_;
    const std::unordered_map<std::string, std::int32_t>* objectIndex_ = nullptr;
    std::unordered_map<std::string, std::vector<std::int32_t>> typeObjects_;
    std::unordered_map<std::string, std::int32_t> predIndex_;
    std::unordered_map<std::string, std::int32_t> funcIndex_;
    std::vector<std::vector<std::int32_t>> slotDomain_;
    std::vector<std::pair<std::string, std::int32_t>> scope_;

    // ---- free parameters ------------------------------------------------------------
    static bool sameTerm(const LTerm& a, const LTerm& b) {
        return a.isVar == b.isVar && a.index == b.index;
    }
    static bool sameLit(const LLit& a, const LLit& b) {
        if (a.predicate != b.predicate || a.negated != b.negated || a.args.size() != b.args.size())
            return false;
        for (std::size_t k = 0; k < a.args.size(); ++k)
            if (!sameTerm(a.args[k], b.args[k])) return false;
        return true;
    }
    static bool mentions(const LLit& l, std::int32_t slot) {
        return std::any_of(l.args.begin(), l.args.end(),
                           [&](const LTerm& t) { return t.isVar && t.index == slot; });
    }
    static bool mentions(const LFormula& f, std::int32_t slot) {
        if (f.kind == LFormula::Kind::Lit) return mentions(f.lit, slot);
        for (const auto& c : f.children)
            if (mentions(c, slot)) return true;
        for (const auto& clause : f.clauses)
            for (const auto& l : clause)
                if (mentions(l, slot)) return true;
        return false;
    }

    /// True when, for predicate `pred`, at most one atom per value of the arguments other than
    /// `position` holds initially and every action that changes the predicate deletes exactly
    /// one required atom and adds exactly one with the same other arguments (so the number per
    /// value never changes).
    static bool countInvariant(const LTask& t, std::int32_t pred, std::int32_t position) {
        std::unordered_set<std::string> keys;
        for (const auto& [p, args] : t.init) {
            if (p != pred) continue;
            std::string key;
            for (std::size_t k = 0; k < args.size(); ++k)
                if (std::int32_t(k) != position)
                    key.append(reinterpret_cast<const char*>(&args[k]), sizeof args[k]);
            if (!keys.insert(key).second) return false;
        }
        for (const auto& a : t.actions) {
            const LLit* add = nullptr;
            const LLit* del = nullptr;
            int adds = 0, dels = 0;
            for (std::size_t e = 0; e < a.effects.size(); ++e) {
                const LEffect& eff = a.effects[e];
                const bool top = eff.vars.empty() && eff.condition.kind == LFormula::Kind::True;
                for (const auto& l : eff.adds)
                    if (l.predicate == pred) {
                        if (!top) return false;
                        add = &l;
                        ++adds;
                    }
                for (const auto& l : eff.dels)
                    if (l.predicate == pred) {
                        if (!top) return false;
                        del = &l;
                        ++dels;
                    }
            }
            if (adds == 0 && dels == 0) continue;
            if (adds != 1 || dels != 1) return false;
            if (std::none_of(a.joinAtoms.begin(), a.joinAtoms.end(),
                             [&](const LLit& j) { return sameLit(j, *del); }))
                return false;
            for (std::size_t k = 0; k < add->args.size(); ++k)
                if (std::int32_t(k) != position && !sameTerm(add->args[k], del->args[k]))
                    return false;
        }
        return true;
    }

    /// True when every value the predicate can take at `position` (initially, or added by
    /// any action) lies in `domain` (sorted): then the parameter's type never excludes the
    /// instance that holds.
    static bool coversValues(const LTask& t, const std::vector<std::int32_t>& domain,
                             std::int32_t pred, std::int32_t position) {
        auto in = [&](std::int32_t o) {
            return std::binary_search(domain.begin(), domain.end(), o);
        };
        for (const auto& [p, args] : t.init)
            if (p == pred && !in(args[std::size_t(position)])) return false;
        for (const auto& a : t.actions)
            for (const auto& eff : a.effects)
                for (const auto& l : eff.adds) {
                    if (l.predicate != pred) continue;
                    const LTerm& term = l.args[std::size_t(position)];
                    if (!term.isVar) {
                        if (!in(term.index)) return false;
                        continue;
                    }
                    for (std::int32_t o : a.slotDomain[std::size_t(term.index)])
                        if (!in(o)) return false;
                }
        return true;
    }

    void compileFreeParameters(LTask& t) {
        // Found on the unchanged task (the invariant check reads every action), applied after.
        std::map<std::pair<std::int32_t, std::int32_t>, bool> invariant;
        std::vector<std::pair<std::size_t, LFreeParameter>> found;
        for (std::size_t ai = 0; ai < t.actions.size(); ++ai) {
            const LAction& a = t.actions[ai];
            for (std::int32_t slot = 0; slot < a.visibleParams; ++slot) {
                // Exactly one join atom mentions the slot, once; nothing else does except
                // that atom's unconditional delete.
                std::int32_t atomIndex = -1, position = -1;
                bool ok = true;
                for (std::size_t j = 0; ok && j < a.joinAtoms.size(); ++j) {
                    const LLit& l = a.joinAtoms[j];
                    for (std::size_t k = 0; k < l.args.size(); ++k)
                        if (l.args[k].isVar && l.args[k].index == slot) {
                            if (atomIndex >= 0) ok = false;
                            atomIndex = std::int32_t(j);
                            position = std::int32_t(k);
                        }
                }
                if (!ok || atomIndex < 0) continue;
                const LLit& atom = a.joinAtoms[std::size_t(atomIndex)];
                if (t.predicates[std::size_t(atom.predicate)].isStatic) continue;
                if (std::any_of(a.checks.begin(), a.checks.end(),
                                [&](const LLit& l) { return mentions(l, slot); }))
                    continue;
                const std::vector<LFormula> single{a.pre};
                const auto& parts = a.pre.kind == LFormula::Kind::And ? a.pre.children : single;
                int atomParts = 0;
                for (const auto& f : parts) {
                    if (f.kind == LFormula::Kind::Lit && sameLit(f.lit, atom))
                        ++atomParts;
                    else if (mentions(f, slot))
                        ok = false;
                }
                if (!ok || atomParts != 1) continue;
                int deletes = 0;
                for (const auto& eff : a.effects) {
                    const bool top = eff.vars.empty() && eff.condition.kind == LFormula::Kind::True;
                    if (mentions(eff.condition, slot)) ok = false;
                    for (const auto& l : eff.adds)
                        if (mentions(l, slot)) ok = false;
                    for (const auto& l : eff.dels)
                        if (mentions(l, slot)) {
                            if (top && sameLit(l, atom))
                                ++deletes;
                            else
                                ok = false;
                        }
                }
                for (const auto& c : a.costTerms)
                    for (const auto& arg : c.args)
                        if (arg.isVar && arg.index == slot) ok = false;
                if (!ok || deletes != 1) continue;
                auto key = std::make_pair(atom.predicate, position);
                auto it = invariant.find(key);
                if (it == invariant.end())
                    it = invariant.emplace(key, countInvariant(t, atom.predicate, position)).first;
                if (!it->second) continue;
                if (!coversValues(t, a.slotDomain[std::size_t(slot)], atom.predicate, position))
                    continue;
                LFreeParameter fp;
                fp.slot = slot;
                fp.variable = d_.actions[std::size_t(a.source)].params[std::size_t(slot)].name;
                fp.atom = atom;
                fp.position = position;
                found.emplace_back(ai, std::move(fp));
            }
        }
        for (auto& [ai, fp] : found) {
            // No join on the atom; a forall delete instead of the delete.
            LAction& a = t.actions[ai];
            const LLit atom = fp.atom;
            auto isAtom = [&](const LLit& l) { return sameLit(l, atom); };
            a.joinAtoms.erase(std::find_if(a.joinAtoms.begin(), a.joinAtoms.end(), isAtom));
            if (a.pre.kind == LFormula::Kind::And) {
                auto& ch = a.pre.children;
                ch.erase(std::find_if(ch.begin(), ch.end(), [&](const LFormula& f) {
                    return f.kind == LFormula::Kind::Lit && isAtom(f.lit);
                }));
                if (ch.size() == 1) {
                    LFormula only = std::move(ch[0]);
                    a.pre = std::move(only);
                }
            } else {
                a.pre = make(LFormula::Kind::True);
            }
            a.paramSlots.erase(std::find(a.paramSlots.begin(), a.paramSlots.end(), fp.slot));
            for (auto& eff : a.effects) {
                if (!eff.vars.empty() || eff.condition.kind != LFormula::Kind::True) continue;
                auto d = std::find_if(eff.dels.begin(), eff.dels.end(), isAtom);
                if (d == eff.dels.end()) continue;
                eff.dels.erase(d);
                break;
            }
            LEffect all;
            all.vars = {fp.slot};
            all.condition = make(LFormula::Kind::True);
            all.dels = {atom};
            a.effects.push_back(std::move(all));
            a.freeParameters.push_back(std::move(fp));
        }
    }

    void markFluents(const Effect& e, LTask& t) {
        if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete) {
            auto it = predIndex_.find(e.atom.predicate);
            if (it != predIndex_.end()) t.predicates[std::size_t(it->second)].isStatic = false;
        }
        for (const auto& c : e.children)
            markFluents(c, t);
    }

    std::vector<std::int32_t> domainOf(const std::vector<std::string>& types) {
        std::vector<std::int32_t> out;
        for (const auto& type : types) {
            auto it = typeObjects_.find(type);
            if (it != typeObjects_.end())
                out.insert(out.end(), it->second.begin(), it->second.end());
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    std::int32_t newSlot(const TypedName& v) {
        const auto slot = std::int32_t(slotDomain_.size());
        slotDomain_.push_back(domainOf(v.types));
        scope_.emplace_back(v.name, slot);
        return slot;
    }

    LTerm term(const Term& t) {
        if (t.isVariable()) {
            for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
                if (it->first == t.name) return {true, it->second};
            return {true, 0}; // the parser rejects undefined variables
        }
        return {false, objectIndex_->at(t.name)};
    }

    LLit lit(const Atom& a, bool negated) {
        LLit l;
        l.predicate = a.predicate == "=" ? -1 : predIndex_.at(a.predicate);
        for (const auto& t : a.args)
            l.args.push_back(term(t));
        l.negated = negated;
        return l;
    }

    static LFormula make(LFormula::Kind k) {
        LFormula f;
        f.kind = k;
        return f;
    }

    /// Flattens nested same-kind connectives and drops neutral elements.
    static LFormula junction(LFormula::Kind k, std::vector<LFormula> parts) {
        const auto neutral =
            k == LFormula::Kind::And ? LFormula::Kind::True : LFormula::Kind::False;
        const auto absorbing =
            k == LFormula::Kind::And ? LFormula::Kind::False : LFormula::Kind::True;
        LFormula out = make(k);
        for (auto& p : parts) {
            if (p.kind == neutral) continue;
            if (p.kind == absorbing) return make(absorbing);
            if (p.kind == k) {
                for (auto& c : p.children)
                    out.children.push_back(std::move(c));
            } else {
                out.children.push_back(std::move(p));
            }
        }
        if (out.children.empty()) return make(neutral);
        if (out.children.size() == 1) return std::move(out.children[0]);
        return out;
    }

    LFormula nnf(const Condition& c, bool negate) {
        using K = Condition::Kind;
        switch (c.kind) {
        case K::Atom: {
            LFormula f = make(LFormula::Kind::Lit);
            f.lit = lit(c.atom, negate);
            return f;
        }
        case K::Not: return nnf(c.children.at(0), !negate);
        case K::And:
        case K::Or: {
            std::vector<LFormula> parts;
            for (const auto& ch : c.children)
                parts.push_back(nnf(ch, negate));
            const bool isAnd = (c.kind == K::And) != negate;
            return junction(isAnd ? LFormula::Kind::And : LFormula::Kind::Or, std::move(parts));
        }
        case K::Imply: {
            std::vector<LFormula> parts;
            parts.push_back(nnf(c.children.at(0), !negate));
            parts.push_back(nnf(c.children.at(1), negate));
            return junction(negate ? LFormula::Kind::And : LFormula::Kind::Or, std::move(parts));
        }
        case K::Exists:
        case K::Forall: {
            const bool isForall = (c.kind == K::Forall) != negate;
            const std::size_t mark = scope_.size();
            LFormula f = make(isForall ? LFormula::Kind::Forall : LFormula::Kind::Exists);
            for (const auto& v : c.variables)
                f.vars.push_back(newSlot(v));
            LFormula body = nnf(c.children.at(0), negate);
            scope_.resize(mark);
            if (body.kind == LFormula::Kind::True || body.kind == LFormula::Kind::False)
                return emptyDomain(f.vars)
                           ? make(isForall ? LFormula::Kind::True : LFormula::Kind::False)
                           : body;
            f.children.push_back(std::move(body));
            if (isForall) precomputeClauses(f);
            return f;
        }
        }
        return make(LFormula::Kind::True);
    }

    bool emptyDomain(const std::vector<std::int32_t>& vars) const {
        return std::any_of(vars.begin(), vars.end(),
                           [&](std::int32_t s) { return slotDomain_[std::size_t(s)].empty(); });
    }

    /// Clause form of a quantifier-free NNF formula, or false when it grows too large.
    static bool liftedCnf(const LFormula& f, std::vector<std::vector<LLit>>& out) {
        switch (f.kind) {
        case LFormula::Kind::True: out.clear(); return true;
        case LFormula::Kind::False: out = {{}}; return true;
        case LFormula::Kind::Lit: out = {{f.lit}}; return true;
        case LFormula::Kind::And: {
            out.clear();
            for (const auto& ch : f.children) {
                std::vector<std::vector<LLit>> part;
                if (!liftedCnf(ch, part)) return false;
                out.insert(out.end(), part.begin(), part.end());
                if (out.size() > kMaxLiftedClauses) return false;
            }
            return true;
        }
        case LFormula::Kind::Or: {
            out = {{}};
            for (const auto& ch : f.children) {
                std::vector<std::vector<LLit>> part;
                if (!liftedCnf(ch, part)) return false;
                std::vector<std::vector<LLit>> next;
                for (const auto& a : out)
                    for (const auto& b : part) {
                        auto merged = a;
                        merged.insert(merged.end(), b.begin(), b.end());
                        next.push_back(std::move(merged));
                        if (next.size() > kMaxLiftedClauses) return false;
                    }
                out = std::move(next);
            }
            return true;
        }
        case LFormula::Kind::Forall:
        case LFormula::Kind::Exists: return false;
        }
        return false;
    }

    static void precomputeClauses(LFormula& f) {
        std::vector<std::vector<LLit>> clauses;
        if (liftedCnf(f.children[0], clauses)) {
            f.hasClauses = true;
            f.clauses = std::move(clauses);
        }
    }

    /// Flattens a conjunction; top-level existentials' variables go to `slots`.
    static void flatten(LFormula f, std::vector<LFormula>& conj, std::vector<std::int32_t>& slots) {
        std::vector<LFormula> work{std::move(f)};
        std::vector<LFormula> out;
        while (!work.empty()) {
            LFormula g = std::move(work.back());
            work.pop_back();
            if (g.kind == LFormula::Kind::And) {
                for (auto& ch : g.children)
                    work.push_back(std::move(ch));
            } else if (g.kind == LFormula::Kind::Exists) {
                for (auto v : g.vars)
                    slots.push_back(v);
                work.push_back(std::move(g.children[0]));
            } else if (g.kind != LFormula::Kind::True) {
                out.push_back(std::move(g));
            }
        }
        std::reverse(out.begin(), out.end());
        for (auto& g : out)
            conj.push_back(std::move(g));
    }

    /// A disjunction whose clause form is much larger than its disjunct count (caldera-like
    /// (or (and ...) (and ...) ...)): such an action is split into one copy per disjunct,
    /// as Fast Downward's translator does, instead of being expanded into clauses.
    static bool worthSplitting(const LFormula& f) {
        if (f.kind != LFormula::Kind::Or || f.children.size() > kMaxSplitCopies) return false;
        double clauses = 1;
        for (const auto& c : f.children)
            clauses *= c.kind == LFormula::Kind::And      ? double(c.children.size())
                       : c.kind == LFormula::Kind::Exists ? 4.0
                                                          : 1.0;
        return clauses > 2.0 * double(f.children.size()) && clauses > 16;
    }

    std::vector<LAction> actions(const Action& a, std::int32_t source) {
        LAction base;
        base.name = a.name;
        base.source = source;
        slotDomain_.clear();
        scope_.clear();
        for (const auto& p : a.params)
            base.paramSlots.push_back(newSlot(p));
        base.visibleParams = std::int32_t(a.params.size());
        LFormula pre = a.hasPrecondition ? nnf(a.precondition, false) : make(LFormula::Kind::True);
        if (a.hasEffect) {
            LEffect top;
            top.condition = make(LFormula::Kind::True);
            std::vector<LEffect> nested;
            effect(a.effect, top, nested, base);
            base.effects.push_back(std::move(top));
            for (auto& e : nested)
                base.effects.push_back(std::move(e));
        }
        base.slotDomain = slotDomain_;

        // Existentials at the top level become parameters (their choice is the action's).
        struct Variant {
            std::vector<LFormula> conj;
            std::vector<std::int32_t> slots;
        };
        std::vector<Variant> done, work(1);
        flatten(std::move(pre), work[0].conj, work[0].slots);
        while (!work.empty()) {
            Variant v = std::move(work.back());
            work.pop_back();
            auto it = std::find_if(v.conj.begin(), v.conj.end(), worthSplitting);
            if (it == v.conj.end() ||
                done.size() + work.size() + it->children.size() > kMaxSplitCopies) {
                done.push_back(std::move(v));
                continue;
            }
            LFormula disjunction = std::move(*it);
            v.conj.erase(it);
            for (auto c = disjunction.children.rbegin(); c != disjunction.children.rend(); ++c) {
                Variant copy = v;
                flatten(std::move(*c), copy.conj, copy.slots);
                work.push_back(std::move(copy));
            }
        }
        std::vector<LAction> out;
        for (auto& v : done) {
            LAction act = base;
            act.paramSlots.insert(act.paramSlots.end(), v.slots.begin(), v.slots.end());
            for (const auto& f : v.conj) {
                if (f.kind != LFormula::Kind::Lit) continue;
                if (f.lit.predicate >= 0 && !f.lit.negated)
                    act.joinAtoms.push_back(f.lit);
                else
                    act.checks.push_back(f.lit);
            }
            act.pre = junction(LFormula::Kind::And, std::move(v.conj));
            if (act.pre.kind == LFormula::Kind::False) continue;
            out.push_back(std::move(act));
        }
        return out;
    }

    void effect(const Effect& e, LEffect& ctx, std::vector<LEffect>& out, LAction& a) {
        switch (e.kind) {
        case Effect::Kind::And:
            for (const auto& ch : e.children)
                effect(ch, ctx, out, a);
            return;
        case Effect::Kind::Add: ctx.adds.push_back(lit(e.atom, false)); return;
        case Effect::Kind::Delete: ctx.dels.push_back(lit(e.atom, false)); return;
        case Effect::Kind::IncreaseCost:
            a.hasCostEffect = true;
            if (e.cost.isNumber) {
                a.costConstant += e.cost.number;
            } else {
                LCostTerm term;
                term.function = funcIndex_.at(e.cost.function.predicate);
                for (const auto& t : e.cost.function.args)
                    term.args.push_back(this->term(t));
                a.costTerms.push_back(std::move(term));
            }
            return;
        case Effect::Kind::Forall: {
            const std::size_t mark = scope_.size();
            LEffect inner;
            inner.vars = ctx.vars;
            for (const auto& v : e.variables)
                inner.vars.push_back(newSlot(v));
            inner.condition = ctx.condition;
            std::vector<LEffect> deeper;
            effect(e.children.at(0), inner, deeper, a);
            scope_.resize(mark);
            out.push_back(std::move(inner));
            for (auto& x : deeper)
                out.push_back(std::move(x));
            return;
        }
        case Effect::Kind::When: {
            LEffect inner;
            inner.vars = ctx.vars;
            std::vector<LFormula> parts;
            parts.push_back(ctx.condition);
            parts.push_back(nnf(e.condition, false));
            inner.condition = junction(LFormula::Kind::And, std::move(parts));
            std::vector<LEffect> deeper;
            effect(e.children.at(0), inner, deeper, a);
            if (inner.condition.kind != LFormula::Kind::False) out.push_back(std::move(inner));
            for (auto& x : deeper)
                out.push_back(std::move(x));
            return;
        }
        }
    }
};

} // namespace

core::Result<LTask> normalise(const Domain& domain, const Problem& problem,
                              const NormaliseOptions& options) {
    return Normaliser(domain, problem, options).run();
}

} // namespace ts::pddl
