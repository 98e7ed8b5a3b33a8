// SPDX-License-Identifier: Apache-2.0
#include "pddl/validator.h"

#include <algorithm>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace ts::pddl {
namespace {

using Env = std::vector<std::pair<std::string, std::string>>;
using State = std::set<std::string>;

class Simulator {
public:
    Simulator(const Domain& d, const Problem& p) : d_(d), p_(p) {
        for (const auto& c : d.constants)
            addObject(c);
        for (const auto& o : p.objects)
            addObject(o);
        for (const auto& nf : p.numericInit)
            numeric_[key(nf.function, {})] = nf.value;
        if (!d.axioms.empty()) {
            auto strata = stratify(d);
            if (strata) strata_ = std::move(*strata); // the parser has rejected the others
            for (const auto& [name, layer] : strata_)
                layers_ = std::max(layers_, layer + 1);
        }
    }

    State initialState() {
        State s;
        for (const auto& a : p_.init)
            s.insert(key(a, {}));
        derive(s);
        return s;
    }

    /// Recomputes the derived atoms of s from its other atoms: none, then stratum by stratum
    /// every rule applied until nothing changes (PDDL 2.2 semantics).
    void derive(State& s) {
        if (layers_ == 0) return;
        std::erase_if(s, [&](const std::string& atom) {
            return strata_.contains(atom.substr(0, atom.find(' ')));
        });
        for (int layer = 0; layer < layers_; ++layer) {
            for (bool changed = true; changed;) {
                changed = false;
                for (const auto& ax : d_.axioms) {
                    if (strata_.at(ax.predicate) != layer) continue;
                    Env env;
                    Atom head{ax.predicate, {}, ax.pos};
                    for (const auto& v : ax.params)
                        head.args.push_back(Term{v.name, v.pos});
                    quantify(ax.params, 0, env, [&] {
                        std::string k = key(head, env);
                        if (!s.contains(k) && holds(ax.body, s, env)) {
                            s.insert(std::move(k));
                            changed = true;
                        }
                        return true;
                    });
                }
            }
        }
    }

    const std::vector<std::string>& objectsOf(const std::vector<std::string>& types) {
        std::string k;
        for (const auto& t : types)
            k += t + " ";
        auto it = domainCache_.find(k);
        if (it != domainCache_.end()) return it->second;
        std::vector<std::string> out;
        for (const auto& name : objectOrder_) {
            const auto& declared = objects_.at(name);
            bool in = false;
            for (const auto& dt : declared)
                for (const auto& t : types)
                    in = in || isSubtype(d_, dt, t);
            if (in) out.push_back(name);
        }
        return domainCache_.emplace(k, std::move(out)).first->second;
    }

    bool objectHasType(const std::string& obj, const std::vector<std::string>& types) const {
        auto it = objects_.find(obj);
        if (it == objects_.end()) return false;
        for (const auto& dt : it->second) {
            bool ok = false;
            for (const auto& t : types)
                ok = ok || isSubtype(d_, dt, t);
            if (!ok) return false;
        }
        return true;
    }
    bool hasObject(const std::string& obj) const { return objects_.contains(obj); }

    static std::string resolve(const Term& t, const Env& env) {
        if (!t.isVariable()) return t.name;
        for (auto it = env.rbegin(); it != env.rend(); ++it)
            if (it->first == t.name) return it->second;
        return t.name;
    }
    static std::string key(const Atom& a, const Env& env) {
        std::string k = a.predicate;
        for (const auto& t : a.args)
            k += " " + resolve(t, env);
        return k;
    }
    static std::string show(const Atom& a, const Env& env) { return "(" + key(a, env) + ")"; }

    bool holds(const Condition& c, const State& s, Env& env) {
        using K = Condition::Kind;
        switch (c.kind) {
        case K::Atom:
            if (c.atom.predicate == "=")
                return resolve(c.atom.args[0], env) == resolve(c.atom.args[1], env);
            return s.contains(key(c.atom, env));
        case K::Not: return !holds(c.children[0], s, env);
        case K::And:
            for (const auto& ch : c.children)
                if (!holds(ch, s, env)) return false;
            return true;
        case K::Or:
            for (const auto& ch : c.children)
                if (holds(ch, s, env)) return true;
            return false;
        case K::Imply: return !holds(c.children[0], s, env) || holds(c.children[1], s, env);
        case K::Exists:
        case K::Forall: {
            const bool isForall = c.kind == K::Forall;
            bool result = isForall;
            quantify(c.variables, 0, env, [&] {
                if (holds(c.children[0], s, env) != isForall) {
                    result = !isForall;
                    return false; // stop
                }
                return true;
            });
            return result;
        }
        }
        return false;
    }

    /// Why c is false in s (c must be false).
    std::string explain(const Condition& c, const State& s, Env& env) {
        using K = Condition::Kind;
        switch (c.kind) {
        case K::Atom: return show(c.atom, env) + " is false";
        case K::Not: {
            const auto& inner = c.children[0];
            if (inner.kind == K::Atom) return show(inner.atom, env) + " is true";
            return "(not ...) fails because its argument holds";
        }
        case K::And:
            for (const auto& ch : c.children)
                if (!holds(ch, s, env)) return explain(ch, s, env);
            return "";
        case K::Or: {
            std::string parts;
            for (const auto& ch : c.children)
                parts += (parts.empty() ? "" : "; ") + explain(ch, s, env);
            return "no alternative of (or ...) holds: " + parts;
        }
        case K::Imply:
            return "the implication's condition holds but its consequence does not: " +
                   explain(c.children[1], s, env);
        case K::Forall: {
            std::string why;
            quantify(c.variables, 0, env, [&] {
                if (holds(c.children[0], s, env)) return true;
                std::string binding;
                for (const auto& v : c.variables)
                    binding += (binding.empty() ? "" : " ") + v.name + "=" +
                               resolve(Term{v.name, {}}, env);
                why = "forall fails for " + binding + ": " + explain(c.children[0], s, env);
                return false;
            });
            return why;
        }
        case K::Exists: {
            std::string vars;
            for (const auto& v : c.variables)
                vars += (vars.empty() ? "" : " ") + v.name;
            return "no " + vars + " satisfies the exists condition";
        }
        }
        return "";
    }

    /// Calls fn for every assignment of vars[i..]; fn returns false to stop.
    bool quantify(const std::vector<TypedName>& vars, std::size_t i, Env& env,
                  const std::function<bool()>& fn) {
        if (i == vars.size()) return fn();
        for (const auto& o : objectsOf(vars[i].types)) {
            env.emplace_back(vars[i].name, o);
            const bool go = quantify(vars, i + 1, env, fn);
            env.pop_back();
            if (!go) return false;
        }
        return true;
    }

    void collect(const Effect& e, const State& s, Env& env, std::vector<std::string>& adds,
                 std::vector<std::string>& dels, std::int64_t& cost, std::string& error) {
        switch (e.kind) {
        case Effect::Kind::And:
            for (const auto& ch : e.children)
                collect(ch, s, env, adds, dels, cost, error);
            return;
        case Effect::Kind::Add: adds.push_back(key(e.atom, env)); return;
        case Effect::Kind::Delete: dels.push_back(key(e.atom, env)); return;
        case Effect::Kind::When:
            if (holds(e.condition, s, env)) collect(e.children[0], s, env, adds, dels, cost, error);
            return;
        case Effect::Kind::Forall:
            quantify(e.variables, 0, env, [&] {
                collect(e.children[0], s, env, adds, dels, cost, error);
                return true;
            });
            return;
        case Effect::Kind::IncreaseCost:
            if (e.cost.isNumber) {
                cost += e.cost.number;
            } else {
                auto it = numeric_.find(key(e.cost.function, env));
                if (it == numeric_.end())
                    error = show(e.cost.function, env) + " has no value";
                else
                    cost += it->second;
            }
            return;
        }
    }

    /// Applies an applicable action; returns its cost.
    std::int64_t apply(const Action& a, Env& env, State& s, std::string& error) {
        std::vector<std::string> adds;
        std::vector<std::string> dels;
        std::int64_t cost = 0;
        if (a.hasEffect) collect(a.effect, s, env, adds, dels, cost, error);
        for (const auto& x : dels)
            s.erase(x);
        for (const auto& x : adds)
            s.insert(x);
        derive(s);
        return cost;
    }

    const Domain& d_;
    const Problem& p_;

private:
    std::unordered_map<std::string, std::vector<std::string>> objects_;
    std::vector<std::string> objectOrder_;
    std::unordered_map<std::string, std::vector<std::string>> domainCache_;
    std::unordered_map<std::string, std::int64_t> numeric_;
    std::map<std::string, int> strata_; ///< derived predicate -> stratum
    int layers_ = 0;

    void addObject(const TypedName& o) {
        if (objects_.emplace(o.name, o.types).second) objectOrder_.push_back(o.name);
    }
};

} // namespace

std::string ValidationReport::summary() const {
    const std::string kind = unitCost ? " (unit cost)" : " (general cost)";
    if (valid) return "plan valid, cost " + std::to_string(cost) + kind;
    if (failedStep >= 0)
        return "step " + std::to_string(failedStep + 1) + " " + failedAction + ": " + reason;
    return "plan invalid: " + reason;
}

ValidationReport validatePlan(const Domain& domain, const Problem& problem,
                              const std::vector<PlanStep>& plan) {
    ValidationReport r;
    r.unitCost = !problem.minimizeTotalCost;
    Simulator sim(domain, problem);
    State s = sim.initialState();
    for (std::size_t i = 0; i < plan.size(); ++i) {
        const PlanStep& step = plan[i];
        auto fail = [&](std::string why) {
            r.failedStep = int(i);
            r.failedAction = step.toString();
            r.reason = std::move(why);
            return r;
        };
        const Action* a = domain.findAction(step.action);
        if (!a) return fail("no action '" + step.action + "' in domain " + domain.name);
        if (a->params.size() != step.args.size())
            return fail("action '" + a->name + "' takes " + std::to_string(a->params.size()) +
                        " arguments, got " + std::to_string(step.args.size()));
        Env env;
        for (std::size_t k = 0; k < a->params.size(); ++k) {
            const auto& arg = step.args[k];
            if (!sim.hasObject(arg)) return fail("unknown object '" + arg + "'");
            if (!sim.objectHasType(arg, a->params[k].types))
                return fail("object '" + arg + "' does not have the type of parameter " +
                            a->params[k].name);
            env.emplace_back(a->params[k].name, arg);
        }
        if (a->hasPrecondition && !sim.holds(a->precondition, s, env))
            return fail("unsatisfied precondition: " + sim.explain(a->precondition, s, env));
        std::string error;
        const std::int64_t cost = sim.apply(*a, env, s, error);
        if (!error.empty()) return fail("cost: " + error);
        r.cost += r.unitCost ? 1 : cost;
        r.stepsApplied = i + 1;
    }
    Env env;
    r.goalSatisfied = !problem.hasGoal || sim.holds(problem.goal, s, env);
    if (!r.goalSatisfied) {
        r.reason = "goal not satisfied: " + sim.explain(problem.goal, s, env);
        return r;
    }
    r.valid = true;
    return r;
}

std::size_t countReachableStates(const Domain& domain, const Problem& problem, std::size_t limit) {
    Simulator sim(domain, problem);
    std::set<State> seen;
    std::deque<State> open;
    State init = sim.initialState();
    seen.insert(init);
    open.push_back(std::move(init));
    while (!open.empty()) {
        State s = std::move(open.front());
        open.pop_front();
        for (const auto& a : domain.actions) {
            Env env;
            sim.quantify(a.params, 0, env, [&] {
                if (a.hasPrecondition && !sim.holds(a.precondition, s, env)) return true;
                State next = s;
                std::string error;
                (void)sim.apply(a, env, next, error);
                if (seen.insert(next).second) open.push_back(std::move(next));
                return seen.size() <= limit;
            });
            if (seen.size() > limit) return limit + 1;
        }
    }
    return seen.size();
}

} // namespace ts::pddl
