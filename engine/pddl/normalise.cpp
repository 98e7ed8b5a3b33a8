// SPDX-License-Identifier: Apache-2.0
#include "pddl/normalise.h"

#include <algorithm>
#include <unordered_set>

namespace ts::pddl {
namespace {

constexpr std::size_t kMaxLiftedClauses = 256;

class Normaliser {
public:
    Normaliser(const Domain& d, const Problem& p) : d_(d), p_(p) {}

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

        for (const auto& a : d_.actions)
            t.actions.push_back(action(a));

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

        slotDomain_.clear();
        scope_.clear();
        t.goal = p_.hasGoal ? nnf(p_.goal, false) : LFormula{};
        t.goalSlotDomain = slotDomain_;
        return t;
    }

private:
    const Domain& d_;
    const Problem& p_;
    const std::unordered_map<std::string, std::int32_t>* objectIndex_ = nullptr;
    std::unordered_map<std::string, std::vector<std::int32_t>> typeObjects_;
    std::unordered_map<std::string, std::int32_t> predIndex_;
    std::unordered_map<std::string, std::int32_t> funcIndex_;
    std::vector<std::vector<std::int32_t>> slotDomain_;
    std::vector<std::pair<std::string, std::int32_t>> scope_;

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

    LAction action(const Action& a) {
        LAction out;
        out.name = a.name;
        slotDomain_.clear();
        scope_.clear();
        for (const auto& p : a.params)
            out.paramSlots.push_back(newSlot(p));
        out.visibleParams = std::int32_t(a.params.size());
        LFormula pre = a.hasPrecondition ? nnf(a.precondition, false) : make(LFormula::Kind::True);
        // Existentials at the top level become parameters (their choice is the action's).
        std::vector<LFormula> conj;
        std::vector<LFormula> work{std::move(pre)};
        while (!work.empty()) {
            LFormula f = std::move(work.back());
            work.pop_back();
            if (f.kind == LFormula::Kind::And) {
                for (auto& ch : f.children)
                    work.push_back(std::move(ch));
            } else if (f.kind == LFormula::Kind::Exists) {
                for (auto v : f.vars)
                    out.paramSlots.push_back(v);
                work.push_back(std::move(f.children[0]));
            } else {
                conj.push_back(std::move(f));
            }
        }
        std::reverse(conj.begin(), conj.end());
        for (const auto& f : conj) {
            if (f.kind != LFormula::Kind::Lit) continue;
            if (f.lit.predicate >= 0 && !f.lit.negated)
                out.joinAtoms.push_back(f.lit);
            else
                out.checks.push_back(f.lit);
        }
        out.pre = junction(LFormula::Kind::And, std::move(conj));

        if (a.hasEffect) {
            LEffect top;
            top.condition = make(LFormula::Kind::True);
            std::vector<LEffect> nested;
            effect(a.effect, top, nested, out);
            out.effects.push_back(std::move(top));
            for (auto& e : nested)
                out.effects.push_back(std::move(e));
        }
        out.slotDomain = slotDomain_;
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

core::Result<LTask> normalise(const Domain& domain, const Problem& problem) {
    return Normaliser(domain, problem).run();
}

} // namespace ts::pddl
