// SPDX-License-Identifier: Apache-2.0
#include "pddl/parser.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/text_file.h"
#include "pddl/diagnostics.h"
#include "pddl/lexer.h"

namespace ts::pddl {
namespace {

const std::set<std::string, std::less<>> kSupportedRequirements = {"strips",
                                                                   "typing",
                                                                   "negative-preconditions",
                                                                   "disjunctive-preconditions",
                                                                   "equality",
                                                                   "existential-preconditions",
                                                                   "universal-preconditions",
                                                                   "quantified-preconditions",
                                                                   "conditional-effects",
                                                                   "adl",
                                                                   "action-costs",
                                                                   "derived-predicates"};

const std::set<std::string, std::less<>> kUnsupportedRequirements = {"durative-actions",
                                                                     "fluents",
                                                                     "numeric-fluents",
                                                                     "object-fluents",
                                                                     "timed-initial-literals",
                                                                     "preferences",
                                                                     "constraints",
                                                                     "duration-inequalities",
                                                                     "continuous-effects",
                                                                     "domain-axioms",
                                                                     "safety-constraints",
                                                                     "expression-evaluation",
                                                                     "open-world",
                                                                     "true-negation",
                                                                     "ucpop",
                                                                     "time",
                                                                     "non-deterministic",
                                                                     "probabilistic-effects"};

std::string at(Pos p) {
    return std::to_string(p.line) + ":" + std::to_string(p.column);
}

bool parseNumber(const std::string& text, std::int64_t& out, bool& integral) {
    double value = 0;
    const char* b = text.data();
    const char* e = b + text.size();
    auto [ptr, ec] = std::from_chars(b, e, value);
    if (ec != std::errc() || ptr != e || !std::isfinite(value)) return false;
    integral = std::floor(value) == value && std::fabs(value) < 9.0e15;
    out = integral ? static_cast<std::int64_t>(value) : 0;
    return true;
}

std::string describeTypes(const std::vector<std::string>& types) {
    if (types.size() == 1) return "'" + types[0] + "'";
    std::string s = "(either";
    for (const auto& t : types)
        s += " " + t;
    return s + ")";
}

class Parser {
public:
    explicit Parser(Diagnostics& diag) : diag_(diag) {}

    // ---- domain ---------------------------------------------------------------------
    std::optional<Domain> domain(const SExpr& root) {
        Domain dom;
        dom.fileName = diag_.fileName();
        dom.pos = root.pos;
        if (!root.isForm("define")) {
            diag_.error(root.pos, "expected '(define (domain NAME) ...)'");
            return std::nullopt;
        }
        if (root.items.size() < 2 || !root.items[1].isForm("domain") ||
            root.items[1].items.size() != 2 || !root.items[1].items[1].isName()) {
            const Pos p = root.items.size() > 1 ? root.items[1].pos : root.pos;
            if (root.items.size() > 1 && root.items[1].isForm("problem"))
                diag_.error(p, "expected a domain file, but this is a problem file");
            else
                diag_.error(p, "expected '(domain NAME)' after 'define'");
            return std::nullopt;
        }
        dom.name = root.items[1].items[1].name;
        auto frame = diag_.frame("in domain " + dom.name);
        domain_ = &dom;

        // Sections in dependency order, whatever their order in the file.
        static const std::vector<std::string> kOrder = {
            ":requirements", ":types", ":constants", ":predicates", ":functions", ":derived",
            ":action"};
        std::vector<std::vector<const SExpr*>> sections(kOrder.size());
        std::set<std::string> seen;
        for (std::size_t i = 2; i < root.items.size(); ++i) {
            const SExpr& s = root.items[i];
            if (!s.isList || s.items.empty() || !s.items[0].isName()) {
                diag_.error(s.pos, "expected a section such as '(:predicates ...)' or "
                                   "'(:action ...)'");
                continue;
            }
            const std::string& head = s.items[0].name;
            auto it = std::find(kOrder.begin(), kOrder.end(), head);
            if (it != kOrder.end()) {
                if (head != ":action" && head != ":derived" && !seen.insert(head).second) {
                    diag_.error(s.pos, "duplicate section '" + head + "'");
                    continue;
                }
                sections[std::size_t(it - kOrder.begin())].push_back(&s);
            } else if (head == ":durative-action") {
                diag_.error(s.pos, "durative actions (:durative-actions) are not supported");
            } else if (head == ":constraints") {
                diag_.error(s.pos, "constraints (:constraints) are not supported");
            } else if (head == ":process" || head == ":event") {
                diag_.error(s.pos, "processes and events (PDDL+) are not supported");
            } else {
                diag_.error(s.pos, "unknown domain section '" + head +
                                       "': expected :requirements, :types, :constants, "
                                       ":predicates, :functions, :derived or :action");
            }
        }
        typeNames_.insert("object");
        for (const SExpr* s : sections[0])
            requirements(*s, dom.requirements);
        for (const SExpr* s : sections[1])
            types(*s, dom);
        computeAncestors(dom);
        for (const SExpr* s : sections[2])
            constants(*s, dom);
        for (const SExpr* s : sections[3])
            predicates(*s, dom);
        for (const SExpr* s : sections[4])
            functions(*s, dom);
        // Heads first: actions and rules may use any derived predicate.
        for (const SExpr* s : sections[5])
            derivedHead(*s, dom);
        for (const SExpr* s : sections[5])
            derived(*s, dom);
        for (const SExpr* s : sections[6])
            action(*s, dom);
        if (diag_.empty() && !dom.axioms.empty()) {
            auto strata = stratify(dom, diag_.fileName());
            if (!strata) diag_.add(strata.error());
        }
        if (!diag_.empty()) return std::nullopt;
        return dom;
    }

    // ---- problem --------------------------------------------------------------------
    std::optional<Problem> problem(const SExpr& root, const Domain& dom) {
        Problem prob;
        prob.fileName = diag_.fileName();
        prob.pos = root.pos;
        if (!root.isForm("define")) {
            diag_.error(root.pos, "expected '(define (problem NAME) ...)'");
            return std::nullopt;
        }
        if (root.items.size() < 2 || !root.items[1].isForm("problem") ||
            root.items[1].items.size() != 2 || !root.items[1].items[1].isName()) {
            const Pos p = root.items.size() > 1 ? root.items[1].pos : root.pos;
            if (root.items.size() > 1 && root.items[1].isForm("domain"))
                diag_.error(p, "expected a problem file, but this is a domain file");
            else
                diag_.error(p, "expected '(problem NAME)' after 'define'");
            return std::nullopt;
        }
        prob.name = root.items[1].items[1].name;
        auto frame = diag_.frame("in problem " + prob.name);
        domain_ = &dom;
        typeNames_.insert("object");
        for (const auto& t : dom.types)
            typeNames_.insert(t.name);
        computeAncestors(dom);
        for (const auto& c : dom.constants) {
            objectTypes_[c.name] = c.types;
            objectPos_[c.name] = c.pos;
        }

        static const std::vector<std::string> kOrder = {":domain", ":requirements", ":objects",
                                                        ":init",   ":goal",         ":metric"};
        std::vector<const SExpr*> sections(kOrder.size(), nullptr);
        for (std::size_t i = 2; i < root.items.size(); ++i) {
            const SExpr& s = root.items[i];
            if (!s.isList || s.items.empty() || !s.items[0].isName()) {
                diag_.error(s.pos, "expected a section such as '(:init ...)' or '(:goal ...)'");
                continue;
            }
            const std::string& head = s.items[0].name;
            auto it = std::find(kOrder.begin(), kOrder.end(), head);
            if (it != kOrder.end()) {
                auto& slot = sections[std::size_t(it - kOrder.begin())];
                if (slot) {
                    diag_.error(s.pos, "duplicate section '" + head + "'");
                    continue;
                }
                slot = &s;
            } else if (head == ":constraints") {
                diag_.error(s.pos, "constraints (:constraints) are not supported");
            } else if (head == ":length") {
                // Ignored by every modern planner; accepted for old files.
            } else {
                diag_.error(s.pos, "unknown problem section '" + head +
                                       "': expected :domain, :requirements, :objects, :init, "
                                       ":goal or :metric");
            }
        }
        if (!sections[0]) {
            diag_.error(root.pos, "missing '(:domain NAME)'");
        } else {
            const SExpr& s = *sections[0];
            if (s.items.size() != 2 || !s.items[1].isName()) {
                diag_.error(s.pos, "expected '(:domain NAME)'");
            } else {
                prob.domainName = s.items[1].name;
                if (prob.domainName != dom.name)
                    diag_.error(s.items[1].pos, "problem is for domain '" + prob.domainName +
                                                    "', but the domain file defines '" + dom.name +
                                                    "'");
            }
        }
        if (sections[1]) requirements(*sections[1], prob.requirements);
        if (sections[2]) {
            auto f = diag_.frame("in :objects");
            prob.objects = typedList(sections[2]->items, 1, false);
            std::vector<TypedName> kept;
            for (auto& o : prob.objects) {
                if (auto it = objectPos_.find(o.name); it != objectPos_.end()) {
                    auto c = std::find_if(dom.constants.begin(), dom.constants.end(),
                                          [&](const TypedName& k) { return k.name == o.name; });
                    if (c != dom.constants.end() && !redeclared_.contains(o.name) &&
                        (fits(o.types, c->types) || fits(c->types, o.types))) {
                        // FF reads this (the IPC logistics and depots problems repeat domain
                        // constants as objects); the domain's declaration stands.
                        core::Error w{core::ErrorCode::BadInput,
                                      "object '" + o.name +
                                          "' is also a constant of the domain, the "
                                          "repetition is ignored"};
                        w.location = diag_.location(o.pos);
                        prob.warnings.push_back(std::move(w));
                        redeclared_.insert(o.name);
                        continue;
                    }
                    const bool isConstant = c != dom.constants.end() && !redeclared_.contains(o.name);
                    diag_.error(o.pos, "duplicate object '" + o.name + "' (" +
                                           (isConstant ? "a constant of the domain of type " +
                                                             describeTypes(c->types)
                                                       : "first declared at " + at(it->second)) +
                                           ")");
                    continue;
                }
                kept.push_back(o);
                objectTypes_[o.name] = o.types;
                objectPos_[o.name] = o.pos;
            }
            prob.objects = std::move(kept);
        }
        if (sections[3]) init(*sections[3], prob);
        if (!sections[4]) {
            diag_.error(root.pos, "missing '(:goal ...)'");
        } else {
            auto f = diag_.frame("in goal");
            const SExpr& s = *sections[4];
            if (s.items.size() != 2) {
                diag_.error(s.pos, "expected exactly one goal condition in '(:goal ...)'");
            } else {
                prob.goal = condition(s.items[1]);
                prob.hasGoal = true;
            }
        }
        if (sections[5]) {
            const SExpr& s = *sections[5];
            if (s.items.size() == 3 && s.items[1].isName("minimize") && s.items[2].isList &&
                s.items[2].items.size() == 1 && s.items[2].items[0].isName("total-cost")) {
                prob.minimizeTotalCost = true;
                if (!dom.findFunction("total-cost"))
                    diag_.error(s.items[2].pos,
                                "the metric uses (total-cost), but the domain does not "
                                "declare it in :functions");
            } else {
                diag_.error(s.pos, "only '(:metric minimize (total-cost))' is supported "
                                   "(:action-costs)");
            }
        }
        if (!diag_.empty()) return std::nullopt;
        return prob;
    }

private:
    Diagnostics& diag_;
    const Domain* domain_ = nullptr;
    std::unordered_set<std::string> typeNames_;
    std::unordered_map<std::string, std::unordered_set<std::string>> ancestors_;
    std::unordered_map<std::string, std::vector<std::string>> objectTypes_;
    std::unordered_map<std::string, Pos> objectPos_;
    std::unordered_set<std::string> redeclared_; ///< domain constants repeated in :objects
    std::unordered_set<std::string> derivedNames_;
    std::vector<std::pair<std::string, std::vector<std::string>>> vars_;

    struct ScopeGuard {
        Parser& p;
        std::size_t size;
        ~ScopeGuard() { p.vars_.resize(size); }
    };

    void requirements(const SExpr& s, std::vector<std::string>& out) {
        for (std::size_t i = 1; i < s.items.size(); ++i) {
            const SExpr& r = s.items[i];
            if (!r.isName() || r.name.size() < 2 || r.name[0] != ':') {
                diag_.error(r.pos, "expected a requirement such as ':strips'");
                continue;
            }
            const std::string name = r.name.substr(1);
            if (kSupportedRequirements.contains(name)) {
                if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
            } else if (kUnsupportedRequirements.contains(name)) {
                diag_.error(r.pos, "requirement ':" + name + "' is not supported");
            } else {
                diag_.error(r.pos, "unknown requirement ':" + name + "'");
            }
        }
    }

    std::vector<std::string> typeSpec(const SExpr& e) {
        if (e.isName()) {
            if (e.name.empty() || e.name[0] == '?' || e.name[0] == ':' || e.name == "-") {
                diag_.error(e.pos, "expected a type name after '-'");
                return {"object"};
            }
            return {e.name};
        }
        if (e.isForm("either") && e.items.size() >= 2) {
            std::vector<std::string> out;
            for (std::size_t i = 1; i < e.items.size(); ++i) {
                if (!e.items[i].isName() || e.items[i].name[0] == '?') {
                    diag_.error(e.items[i].pos, "expected a type name in '(either ...)'");
                    continue;
                }
                if (std::find(out.begin(), out.end(), e.items[i].name) == out.end())
                    out.push_back(e.items[i].name);
            }
            if (out.empty()) out.push_back("object");
            return out;
        }
        diag_.error(e.pos, "expected a type name or '(either TYPE ...)' after '-'");
        return {"object"};
    }

    bool checkType(const std::string& t, Pos pos) {
        if (typeNames_.contains(t)) return true;
        diag_.error(pos, "undefined type '" + t + "'");
        return false;
    }

    /// NAME... [- TYPE] NAME... [- TYPE]...; `variables` says which kind of name is expected.
    std::vector<TypedName> typedList(const std::vector<SExpr>& items, std::size_t start,
                                     bool variables, bool checkTypes = true) {
        std::vector<TypedName> out;
        std::size_t pendingFrom = 0;
        for (std::size_t i = start; i < items.size(); ++i) {
            const SExpr& e = items[i];
            if (e.isName("-")) {
                if (i + 1 >= items.size()) {
                    diag_.error(e.pos, "expected a type after '-'");
                    break;
                }
                auto types = typeSpec(items[i + 1]);
                if (checkTypes)
                    for (const auto& t : types)
                        checkType(t, items[i + 1].pos);
                if (pendingFrom == out.size())
                    diag_.error(e.pos, "'-' must follow at least one name");
                for (std::size_t k = pendingFrom; k < out.size(); ++k)
                    out[k].types = types;
                pendingFrom = out.size();
                ++i;
                continue;
            }
            if (!e.isName()) {
                diag_.error(e.pos,
                            variables ? "expected a variable such as '?x'" : "expected a name");
                continue;
            }
            const bool isVar = e.name[0] == '?';
            if (variables && (!isVar || e.name.size() < 2)) {
                diag_.error(e.pos, "expected a variable such as '?x', got '" + e.name + "'");
                continue;
            }
            if (!variables && (isVar || e.name[0] == ':')) {
                diag_.error(e.pos, "expected a name, got '" + e.name + "'");
                continue;
            }
            out.push_back({e.name, {"object"}, e.pos});
        }
        return out;
    }

    void types(const SExpr& s, Domain& dom) {
        auto f = diag_.frame("in :types");
        auto list = typedList(s.items, 1, false, false);
        std::unordered_map<std::string, Pos> declared;
        for (const auto& t : list) {
            if (t.name == "object") {
                if (!(t.types.size() == 1 && t.types[0] == "object"))
                    diag_.error(t.pos, "the root type 'object' cannot have a parent type");
                continue;
            }
            if (t.name == "either" || t.name == "number") {
                diag_.error(t.pos, "'" + t.name + "' cannot be declared as a type");
                continue;
            }
            if (auto it = declared.find(t.name); it != declared.end()) {
                // A second declaration with other parents is multiple inheritance (as in
                // IPC storage); the same parents again is a plain duplicate.
                auto& decl = *std::find_if(dom.types.begin(), dom.types.end(),
                                           [&](const TypeDecl& d) { return d.name == t.name; });
                bool added = false;
                for (const auto& p : t.types)
                    if (p != "object" && std::find(decl.parents.begin(), decl.parents.end(), p) ==
                                             decl.parents.end()) {
                        if (decl.parents.size() == 1 && decl.parents[0] == "object")
                            decl.parents.clear();
                        decl.parents.push_back(p);
                        added = true;
                    }
                if (!added) {
                    // FF and Fast Downward accept the repetition; so do we, with a warning.
                    core::Error w{core::ErrorCode::BadInput,
                                  "duplicate type '" + t.name + "' (first declared at " +
                                      at(it->second) + "), the repetition is ignored"};
                    w.location = diag_.location(t.pos);
                    dom.warnings.push_back(std::move(w));
                }
                continue;
            }
            declared[t.name] = t.pos;
            dom.types.push_back({t.name, t.types, t.pos});
            typeNames_.insert(t.name);
        }
        // Parents used but not declared are declared implicitly as subtypes of object.
        const std::size_t n = dom.types.size();
        for (std::size_t i = 0; i < n; ++i) {
            for (const auto& p : dom.types[i].parents) {
                if (typeNames_.contains(p)) continue;
                typeNames_.insert(p);
                dom.types.push_back({p, {"object"}, dom.types[i].pos});
            }
        }
        // Cycles.
        std::unordered_map<std::string, const TypeDecl*> byName;
        for (const auto& t : dom.types)
            byName[t.name] = &t;
        std::unordered_map<std::string, int> state; // 1 visiting, 2 done
        std::function<bool(const std::string&)> visit = [&](const std::string& name) {
            auto& st = state[name];
            if (st == 2) return false;
            if (st == 1) return true;
            st = 1;
            bool cyclic = false;
            if (auto it = byName.find(name); it != byName.end())
                for (const auto& p : it->second->parents)
                    cyclic = cyclic || visit(p);
            state[name] = 2;
            return cyclic;
        };
        for (auto& t : dom.types) {
            state.clear();
            if (visit(t.name)) {
                diag_.error(t.pos, "type '" + t.name + "' inherits from itself");
                t.parents = {"object"};
            }
        }
    }

    void computeAncestors(const Domain& dom) {
        ancestors_.clear();
        for (const auto& name : typeNames_) {
            std::unordered_set<std::string> anc{name, "object"};
            std::vector<std::string> frontier{name};
            while (!frontier.empty()) {
                std::string t = frontier.back();
                frontier.pop_back();
                for (const auto& d : dom.types)
                    if (d.name == t)
                        for (const auto& p : d.parents)
                            if (anc.insert(p).second) frontier.push_back(p);
            }
            ancestors_[name] = std::move(anc);
        }
    }

    [[nodiscard]] bool subtype(const std::string& t, const std::string& ancestor) const {
        auto it = ancestors_.find(t);
        return it != ancestors_.end() ? it->second.contains(ancestor) : t == ancestor;
    }

    /// Every type of `arg` must lie under one of `param` (constants and objects).
    [[nodiscard]] bool known(const std::vector<std::string>& types) const {
        return std::all_of(types.begin(), types.end(),
                           [&](const std::string& t) { return typeNames_.contains(t); });
    }
    [[nodiscard]] bool fits(const std::vector<std::string>& arg,
                            const std::vector<std::string>& param) const {
        if (!known(arg) || !known(param)) return true; // already reported as undefined
        return std::all_of(arg.begin(), arg.end(), [&](const std::string& a) {
            return std::any_of(param.begin(), param.end(),
                               [&](const std::string& p) { return subtype(a, p); });
        });
    }
    /// A variable may be narrower or wider than the parameter, but not disjoint from it.
    [[nodiscard]] bool overlaps(const std::vector<std::string>& arg,
                                const std::vector<std::string>& param) const {
        if (!known(arg) || !known(param)) return true;
        return std::any_of(arg.begin(), arg.end(), [&](const std::string& a) {
            return std::any_of(param.begin(), param.end(), [&](const std::string& p) {
                return subtype(a, p) || subtype(p, a) || sharesSubtype(a, p);
            });
        });
    }
    [[nodiscard]] bool sharesSubtype(const std::string& a, const std::string& b) const {
        for (const auto& [t, anc] : ancestors_)
            if (anc.contains(a) && anc.contains(b)) return true;
        return false;
    }

    void constants(const SExpr& s, Domain& dom) {
        auto f = diag_.frame("in :constants");
        for (auto& c : typedList(s.items, 1, false)) {
            if (auto it = objectPos_.find(c.name); it != objectPos_.end()) {
                diag_.error(c.pos, "duplicate constant '" + c.name + "' (first declared at " +
                                       at(it->second) + ")");
                continue;
            }
            objectTypes_[c.name] = c.types;
            objectPos_[c.name] = c.pos;
            dom.constants.push_back(std::move(c));
        }
    }

    /// A variable list. A repeated name is an error where variables bind (action
    /// parameters, quantifiers, rule heads); in a declaration (`warnings`, for :predicates
    /// and :functions) the names only count the arguments, so FF and Fast Downward accept
    /// "(in ?obj ?obj)" and so do we, with a warning.
    std::vector<TypedName> parameters(const std::vector<SExpr>& items, std::size_t start,
                                      std::vector<core::Error>* warnings = nullptr) {
        auto params = typedList(items, start, true);
        std::unordered_map<std::string, Pos> seen;
        for (const auto& p : params) {
            if (auto it = seen.find(p.name); it == seen.end()) {
                seen[p.name] = p.pos;
            } else if (warnings) {
                core::Error w{core::ErrorCode::BadInput,
                              "parameter name '" + p.name + "' repeated (first at " +
                                  at(it->second) + "); a declaration only counts its arguments"};
                w.location = diag_.location(p.pos);
                warnings->push_back(std::move(w));
            } else {
                diag_.error(p.pos, "duplicate parameter '" + p.name + "' (first at " +
                                       at(it->second) + ")");
            }
        }
        return params;
    }

    void predicates(const SExpr& s, Domain& dom) {
        auto f = diag_.frame("in :predicates");
        std::unordered_map<std::string, Pos> seen;
        for (std::size_t i = 1; i < s.items.size(); ++i) {
            const SExpr& e = s.items[i];
            if (!e.isList || e.items.empty() || !e.items[0].isName() || e.items[0].name[0] == '?' ||
                e.items[0].name[0] == ':') {
                diag_.error(e.pos, "expected a predicate declaration '(NAME ?x ...)'");
                continue;
            }
            PredicateDecl p{e.items[0].name, {}, e.pos};
            if (p.name == "=" || p.name == "and" || p.name == "or" || p.name == "not") {
                diag_.error(e.pos, "'" + p.name + "' cannot be declared as a predicate");
                continue;
            }
            auto pf = diag_.frame("in predicate " + p.name);
            p.params = parameters(e.items, 1, &dom.warnings);
            if (auto it = seen.find(p.name); it != seen.end()) {
                diag_.error(e.pos, "duplicate predicate '" + p.name + "' (first declared at " +
                                       at(it->second) + ")");
                continue;
            }
            seen[p.name] = e.pos;
            dom.predicates.push_back(std::move(p));
        }
    }

    void functions(const SExpr& s, Domain& dom) {
        auto f = diag_.frame("in :functions");
        std::unordered_map<std::string, Pos> seen;
        for (std::size_t i = 1; i < s.items.size(); ++i) {
            const SExpr& e = s.items[i];
            if (e.isName("-")) {
                if (i + 1 < s.items.size() && s.items[i + 1].isName("number")) {
                    ++i;
                    continue;
                }
                diag_.error(e.pos, "only numeric functions ('- number') are supported; "
                                   "object fluents (:object-fluents) are not");
                ++i;
                continue;
            }
            if (!e.isList || e.items.empty() || !e.items[0].isName() || e.items[0].name[0] == '?') {
                diag_.error(e.pos, "expected a function declaration '(NAME ?x ...)'");
                continue;
            }
            FunctionDecl fn{e.items[0].name, {}, e.pos};
            fn.params = parameters(e.items, 1, &dom.warnings);
            if (auto it = seen.find(fn.name); it != seen.end()) {
                diag_.error(e.pos, "duplicate function '" + fn.name + "' (first declared at " +
                                       at(it->second) + ")");
                continue;
            }
            if (fn.name == "total-cost" && !fn.params.empty())
                diag_.error(e.pos, "(total-cost) takes no parameters");
            seen[fn.name] = e.pos;
            dom.functions.push_back(std::move(fn));
        }
    }

    /// (:derived (NAME ?x - t ...) CONDITION): checks the form and declares NAME when
    /// :predicates does not (from the head's types).
    const SExpr* derivedHeadOf(const SExpr& s) {
        if (s.items.size() != 3 || !s.items[1].isList || s.items[1].items.empty() ||
            !s.items[1].items[0].isName() || s.items[1].items[0].name[0] == '?' ||
            s.items[1].items[0].name[0] == ':')
            return nullptr;
        return &s.items[1];
    }

    void derivedHead(const SExpr& s, Domain& dom) {
        const SExpr* head = derivedHeadOf(s);
        if (!head) {
            diag_.error(s.pos, "expected '(:derived (PREDICATE ?x ...) CONDITION)'");
            return;
        }
        const std::string& name = head->items[0].name;
        derivedNames_.insert(name);
        if (dom.findPredicate(name)) return;
        if (name == "=" || name == "and" || name == "or" || name == "not") {
            diag_.error(head->pos, "'" + name + "' cannot be a derived predicate");
            return;
        }
        auto f = diag_.frame("in derived predicate " + name);
        std::vector<core::Error> ignored; // reported when the rule itself is read
        dom.predicates.push_back({name, parameters(head->items, 1, &ignored), head->pos});
    }

    void derived(const SExpr& s, Domain& dom) {
        const SExpr* head = derivedHeadOf(s);
        if (!head) return; // reported by derivedHead
        DerivedAxiom ax;
        ax.predicate = head->items[0].name;
        ax.pos = s.pos;
        auto f = diag_.frame("in derived predicate " + ax.predicate);
        ax.params = parameters(head->items, 1);
        const PredicateDecl* decl = dom.findPredicate(ax.predicate);
        if (!decl) return; // reported by derivedHead
        if (decl->params.size() != ax.params.size()) {
            diag_.error(head->pos, "wrong arity: predicate '" + ax.predicate + "' takes " +
                                       std::to_string(decl->params.size()) + " argument" +
                                       (decl->params.size() == 1 ? "" : "s") + ", got " +
                                       std::to_string(ax.params.size()));
            return;
        }
        for (std::size_t i = 0; i < ax.params.size(); ++i) {
            auto& p = ax.params[i];
            const auto& want = decl->params[i].types;
            // An untyped head variable takes the declared type.
            if (p.types == std::vector<std::string>{"object"})
                p.types = want;
            else if (!overlaps(p.types, want))
                diag_.error(p.pos, "type mismatch: '" + p.name + "' is of type " +
                                       describeTypes(p.types) + ", but argument " +
                                       std::to_string(i + 1) + " of '" + ax.predicate +
                                       "' must be of type " + describeTypes(want));
        }
        ScopeGuard guard{*this, vars_.size()};
        for (const auto& p : ax.params)
            vars_.emplace_back(p.name, p.types);
        {
            auto bf = diag_.frame("in its condition");
            ax.body = condition(s.items[2]);
        }
        dom.axioms.push_back(std::move(ax));
    }

    void action(const SExpr& s, Domain& dom) {
        if (s.items.size() < 2 || !s.items[1].isName() || s.items[1].name[0] == ':' ||
            s.items[1].name[0] == '?') {
            diag_.error(s.pos, "expected an action name after ':action'");
            return;
        }
        Action a;
        a.name = s.items[1].name;
        a.pos = s.pos;
        auto f = diag_.frame("in action " + a.name);
        if (auto* prev = dom.findAction(a.name)) {
            diag_.error(s.items[1].pos, "duplicate action '" + a.name + "' (first defined at " +
                                            at(prev->pos) + ")");
            return;
        }
        const SExpr* params = nullptr;
        const SExpr* pre = nullptr;
        const SExpr* eff = nullptr;
        for (std::size_t i = 2; i < s.items.size(); ++i) {
            const SExpr& key = s.items[i];
            if (!key.isName() || key.name[0] != ':') {
                diag_.error(key.pos, "expected ':parameters', ':precondition' or ':effect'");
                continue;
            }
            if (i + 1 >= s.items.size()) {
                diag_.error(key.pos, "missing value after '" + key.name + "'");
                break;
            }
            const SExpr* value = &s.items[i + 1];
            ++i;
            const SExpr** slot = nullptr;
            if (key.name == ":parameters")
                slot = &params;
            else if (key.name == ":precondition")
                slot = &pre;
            else if (key.name == ":effect")
                slot = &eff;
            else if (key.name == ":duration")
                diag_.error(key.pos, "':duration' belongs to durative actions "
                                     "(:durative-actions), which are not supported");
            else
                diag_.error(key.pos, "unknown action key '" + key.name +
                                         "': expected ':parameters', ':precondition' or "
                                         "':effect'");
            if (!slot) continue;
            if (*slot) diag_.error(key.pos, "duplicate '" + key.name + "'");
            *slot = value;
        }
        ScopeGuard guard{*this, vars_.size()};
        if (params) {
            auto pf = diag_.frame("in :parameters");
            if (!params->isList)
                diag_.error(params->pos, "expected a parameter list '(?x - type ...)'");
            else
                a.params = parameters(params->items, 0);
        }
        for (const auto& p : a.params)
            vars_.emplace_back(p.name, p.types);
        if (pre) {
            auto pf = diag_.frame("in precondition");
            a.precondition = condition(*pre);
            a.hasPrecondition = true;
        }
        if (eff) {
            auto ef = diag_.frame("in effect");
            a.effect = effect(*eff, false);
            a.hasEffect = true;
        }
        dom.actions.push_back(std::move(a));
    }

    const std::vector<std::string>* lookupVariable(const std::string& name) const {
        for (auto it = vars_.rbegin(); it != vars_.rend(); ++it)
            if (it->first == name) return &it->second;
        return nullptr;
    }

    /// Arguments of an atom or function term: variables in scope, constants, objects.
    std::vector<Term> terms(const SExpr& e, const std::vector<TypedName>* params,
                            const std::string& what) {
        std::vector<Term> args;
        for (std::size_t i = 1; i < e.items.size(); ++i) {
            const SExpr& a = e.items[i];
            if (!a.isName()) {
                diag_.error(a.pos, "expected a variable or object name as argument " +
                                       std::to_string(i) + " of '" + what +
                                       "' (nested terms are not supported)");
                continue;
            }
            Term t{a.name, a.pos};
            const std::vector<std::string>* types = nullptr;
            bool isVar = t.isVariable();
            if (isVar) {
                types = lookupVariable(a.name);
                if (!types) diag_.error(a.pos, "undefined variable '" + a.name + "'");
            } else {
                auto it = objectTypes_.find(a.name);
                if (it == objectTypes_.end())
                    diag_.error(a.pos, "undefined object or constant '" + a.name + "'");
                else
                    types = &it->second;
            }
            if (types && params && i - 1 < params->size()) {
                const auto& want = (*params)[i - 1].types;
                const bool ok = isVar ? overlaps(*types, want) : fits(*types, want);
                if (!ok)
                    diag_.error(a.pos, "type mismatch: '" + a.name + "' is of type " +
                                           describeTypes(*types) + ", but argument " +
                                           std::to_string(i) + " of '" + what +
                                           "' must be of type " + describeTypes(want));
            }
            args.push_back(std::move(t));
        }
        return args;
    }

    Atom atom(const SExpr& e) {
        Atom result;
        result.pos = e.pos;
        const std::string& name = e.items[0].name;
        result.predicate = name;
        if (name == "=") {
            if (e.items.size() != 3)
                diag_.error(e.pos, "equality '(= a b)' takes 2 arguments, got " +
                                       std::to_string(e.items.size() - 1));
            result.args = terms(e, nullptr, "=");
            return result;
        }
        const PredicateDecl* decl = domain_->findPredicate(name);
        if (!decl) {
            if (domain_->findFunction(name))
                diag_.error(e.pos, "'" + name +
                                       "' is a function, not a predicate (numeric "
                                       "conditions are not supported)");
            else
                diag_.error(e.items[0].pos, "undefined predicate '" + name + "'");
            result.args = terms(e, nullptr, name);
            return result;
        }
        if (e.items.size() - 1 != decl->params.size())
            diag_.error(e.pos, "wrong arity: predicate '" + name + "' takes " +
                                   std::to_string(decl->params.size()) + " argument" +
                                   (decl->params.size() == 1 ? "" : "s") + ", got " +
                                   std::to_string(e.items.size() - 1));
        result.args = terms(e, &decl->params, name);
        return result;
    }

    std::vector<TypedName> quantifiedVariables(const SExpr& e) {
        if (!e.isList) {
            diag_.error(e.pos, "expected a variable list '(?x - type ...)'");
            return {};
        }
        return parameters(e.items, 0);
    }

    Condition condition(const SExpr& e) {
        Condition c;
        c.pos = e.pos;
        if (!e.isList) {
            diag_.error(e.pos, "expected a condition '(...)', got '" + e.name + "'");
            return c;
        }
        if (e.items.empty()) return c; // () is the empty conjunction
        if (!e.items[0].isName()) {
            diag_.error(e.items[0].pos, "expected a predicate or connective name");
            return c;
        }
        const std::string& head = e.items[0].name;
        const std::size_t nargs = e.items.size() - 1;
        auto children = [&](std::size_t from) {
            for (std::size_t i = from; i < e.items.size(); ++i)
                c.children.push_back(condition(e.items[i]));
        };
        if (head == "and" || head == "or") {
            c.kind = head == "and" ? Condition::Kind::And : Condition::Kind::Or;
            children(1);
        } else if (head == "not") {
            c.kind = Condition::Kind::Not;
            if (nargs != 1)
                diag_.error(e.pos, "'not' takes 1 argument, got " + std::to_string(nargs));
            if (nargs >= 1) c.children.push_back(condition(e.items[1]));
        } else if (head == "imply") {
            c.kind = Condition::Kind::Imply;
            if (nargs != 2)
                diag_.error(e.pos, "'imply' takes 2 arguments, got " + std::to_string(nargs));
            if (nargs >= 2) children(1);
            if (c.children.size() > 2) c.children.resize(2);
        } else if (head == "exists" || head == "forall") {
            c.kind = head == "exists" ? Condition::Kind::Exists : Condition::Kind::Forall;
            if (nargs != 2) {
                diag_.error(e.pos, "'" + head + "' takes a variable list and a condition");
                return c;
            }
            c.variables = quantifiedVariables(e.items[1]);
            ScopeGuard guard{*this, vars_.size()};
            for (const auto& v : c.variables)
                vars_.emplace_back(v.name, v.types);
            c.children.push_back(condition(e.items[2]));
        } else if (head == "<" || head == ">" || head == "<=" || head == ">=") {
            diag_.error(e.pos,
                        "numeric comparison '" + head + "' (:numeric-fluents) is not supported");
        } else if (head == "preference") {
            diag_.error(e.pos, "preferences (:preferences) are not supported");
        } else if (head == "at" && nargs == 2 && e.items[1].isName() &&
                   (e.items[1].name == "start" || e.items[1].name == "end")) {
            diag_.error(e.pos, "temporal condition '(at " + e.items[1].name +
                                   " ...)' (:durative-actions) is not supported");
        } else {
            c.kind = Condition::Kind::Atom;
            c.atom = atom(e);
            if (head == "=" && nargs == 2 && e.items[1].isList)
                diag_.error(e.pos, "numeric comparison '=' (:numeric-fluents) is not supported");
        }
        return c;
    }

    CostExpr costExpr(const SExpr& e) {
        CostExpr c;
        c.pos = e.pos;
        if (e.isName()) {
            bool integral = false;
            if (!parseNumber(e.name, c.number, integral)) {
                diag_.error(e.pos, "expected a number or a function term, got '" + e.name + "'");
            } else if (!integral || c.number < 0) {
                diag_.error(e.pos,
                            "action costs must be non-negative integers, got '" + e.name + "'");
            }
            return c;
        }
        c.isNumber = false;
        if (e.items.empty() || !e.items[0].isName()) {
            diag_.error(e.pos, "expected a function term '(NAME args...)'");
            return c;
        }
        const std::string& name = e.items[0].name;
        c.function.predicate = name;
        c.function.pos = e.pos;
        const FunctionDecl* fn = domain_->findFunction(name);
        if (!fn) {
            if (name == "+" || name == "-" || name == "*" || name == "/")
                diag_.error(e.pos, "arithmetic '" + name +
                                       "' in costs (:numeric-fluents) is not supported");
            else
                diag_.error(e.items[0].pos, "undefined function '" + name + "'");
            return c;
        }
        if (name == "total-cost") {
            diag_.error(e.pos, "(total-cost) cannot be used as a cost value");
            return c;
        }
        if (e.items.size() - 1 != fn->params.size())
            diag_.error(e.pos, "wrong arity: function '" + name + "' takes " +
                                   std::to_string(fn->params.size()) + " arguments, got " +
                                   std::to_string(e.items.size() - 1));
        c.function.args = terms(e, &fn->params, name);
        return c;
    }

    Effect effect(const SExpr& e, bool nested) {
        Effect eff;
        eff.pos = e.pos;
        if (!e.isList) {
            diag_.error(e.pos, "expected an effect '(...)', got '" + e.name + "'");
            return eff;
        }
        if (e.items.empty()) return eff;
        if (!e.items[0].isName()) {
            diag_.error(e.items[0].pos, "expected a predicate or effect keyword");
            return eff;
        }
        const std::string& head = e.items[0].name;
        const std::size_t nargs = e.items.size() - 1;
        if (head == "and") {
            for (std::size_t i = 1; i < e.items.size(); ++i)
                eff.children.push_back(effect(e.items[i], nested));
        } else if (head == "not") {
            eff.kind = Effect::Kind::Delete;
            if (nargs != 1 || !e.items[1].isList || e.items[1].items.empty() ||
                !e.items[1].items[0].isName()) {
                diag_.error(e.pos, "expected '(not (PREDICATE args...))' in an effect");
                return eff;
            }
            eff.atom = effectAtom(e.items[1]);
        } else if (head == "forall") {
            eff.kind = Effect::Kind::Forall;
            if (nargs != 2) {
                diag_.error(e.pos, "'forall' takes a variable list and an effect");
                return eff;
            }
            eff.variables = quantifiedVariables(e.items[1]);
            ScopeGuard guard{*this, vars_.size()};
            for (const auto& v : eff.variables)
                vars_.emplace_back(v.name, v.types);
            eff.children.push_back(effect(e.items[2], true));
        } else if (head == "when") {
            eff.kind = Effect::Kind::When;
            if (nargs != 2) {
                diag_.error(e.pos, "'when' takes a condition and an effect");
                return eff;
            }
            {
                auto f = diag_.frame("in effect condition");
                eff.condition = condition(e.items[1]);
            }
            eff.children.push_back(effect(e.items[2], true));
        } else if (head == "increase") {
            eff.kind = Effect::Kind::IncreaseCost;
            if (nargs != 2 || !e.items[1].isList || e.items[1].items.size() != 1 ||
                !e.items[1].items[0].isName("total-cost")) {
                diag_.error(e.pos, "only '(increase (total-cost) VALUE)' is supported "
                                   "(numeric fluents other than total-cost are not)");
                return eff;
            }
            if (!domain_->findFunction("total-cost"))
                diag_.error(e.items[1].pos, "(total-cost) is not declared in :functions");
            if (nested)
                diag_.error(e.pos, "(increase (total-cost) ...) inside 'when' or 'forall' is "
                                   "not supported");
            eff.cost = costExpr(e.items[2]);
        } else if (head == "decrease" || head == "assign" || head == "scale-up" ||
                   head == "scale-down") {
            diag_.error(e.pos, "numeric effect '" + head + "' (:numeric-fluents) is not supported");
        } else if (head == "at" && nargs == 2 && e.items[1].isName() &&
                   (e.items[1].name == "start" || e.items[1].name == "end")) {
            diag_.error(e.pos, "temporal effect '(at " + e.items[1].name +
                                   " ...)' (:durative-actions) is not supported");
        } else {
            eff.kind = Effect::Kind::Add;
            eff.atom = effectAtom(e);
        }
        return eff;
    }

    Atom effectAtom(const SExpr& e) {
        if (e.items[0].isName("=")) {
            diag_.error(e.pos, "equality cannot be an effect");
            return Atom{};
        }
        if (derivedNames_.contains(e.items[0].name))
            diag_.error(e.pos, "'" + e.items[0].name +
                                   "' is a derived predicate: its value comes from its :derived "
                                   "rules, no effect can change it");
        return atom(e);
    }

    void init(const SExpr& s, Problem& prob) {
        auto f = diag_.frame("in :init");
        for (std::size_t i = 1; i < s.items.size(); ++i) {
            const SExpr& e = s.items[i];
            if (!e.isList || e.items.empty() || !e.items[0].isName()) {
                diag_.error(e.pos, "expected a ground atom '(PREDICATE object...)'");
                continue;
            }
            const std::string& head = e.items[0].name;
            if (head == "not") continue; // closed world: negative literals are implicit
            if (head == "at" && e.items.size() == 3 && e.items[1].isName() &&
                !e.items[1].name.empty() &&
                (std::isdigit(static_cast<unsigned char>(e.items[1].name[0])) != 0) &&
                e.items[2].isList) {
                diag_.error(e.pos, "timed initial literals (:timed-initial-literals) are not "
                                   "supported");
                continue;
            }
            if (head == "=") {
                numericInit(e, prob);
                continue;
            }
            if (domain_->isDerived(head)) {
                diag_.error(e.pos, "'" + head +
                                       "' is a derived predicate: its value comes from its "
                                       ":derived rules and cannot be given in :init");
                continue;
            }
            Atom a = atom(e);
            for (const auto& t : a.args)
                if (t.isVariable())
                    diag_.error(t.pos, "variable '" + t.name + "' in :init (expected objects)");
            prob.init.push_back(std::move(a));
        }
    }

    void numericInit(const SExpr& e, Problem& prob) {
        if (e.items.size() != 3 || !e.items[1].isList || !e.items[2].isName() ||
            e.items[1].items.empty() || !e.items[1].items[0].isName()) {
            diag_.error(e.pos, "expected '(= (FUNCTION object...) NUMBER)'");
            return;
        }
        NumericFact nf;
        nf.pos = e.pos;
        if (e.items[1].items[0].isName("total-cost")) {
            if (e.items[1].items.size() != 1)
                diag_.error(e.items[1].pos, "(total-cost) takes no arguments");
            if (!domain_->findFunction("total-cost"))
                diag_.error(e.items[1].pos, "(total-cost) is not declared in :functions");
            nf.function = Atom{"total-cost", {}, e.items[1].pos};
        } else {
            nf.function = costExpr(e.items[1]).function;
        }
        bool integral = false;
        if (!parseNumber(e.items[2].name, nf.value, integral))
            diag_.error(e.items[2].pos, "expected a number, got '" + e.items[2].name + "'");
        else if (!integral || nf.value < 0)
            diag_.error(e.items[2].pos, "action costs must be non-negative integers, got '" +
                                            e.items[2].name + "'");
        prob.numericInit.push_back(std::move(nf));
    }
};

template <typename T, typename F>
ParseOutcome<T> run(std::string_view text, const std::string& fileName, F&& body) {
    Diagnostics diag(fileName);
    ParseOutcome<T> out;
    auto tree = readSExpr(text, fileName);
    if (!tree) {
        diag.add(tree.error());
    } else {
        Parser parser(diag);
        out.value = body(parser, *tree);
    }
    out.diagnostics = diag.take();
    if (!out.diagnostics.empty()) out.value.reset();
    return out;
}

} // namespace

ParseOutcome<Domain> parseDomainAll(std::string_view text, std::string fileName) {
    return run<Domain>(text, fileName, [](Parser& p, const SExpr& root) { return p.domain(root); });
}

ParseOutcome<Problem> parseProblemAll(std::string_view text, std::string fileName,
                                      const Domain& domain) {
    return run<Problem>(text, fileName,
                        [&](Parser& p, const SExpr& root) { return p.problem(root, domain); });
}

core::Result<Domain> parseDomain(std::string_view text, std::string fileName) {
    auto out = parseDomainAll(text, std::move(fileName));
    if (!out.ok()) return core::fail(summarise(out.diagnostics));
    return std::move(*out.value);
}

core::Result<Problem> parseProblem(std::string_view text, std::string fileName,
                                   const Domain& domain) {
    auto out = parseProblemAll(text, std::move(fileName), domain);
    if (!out.ok()) return core::fail(summarise(out.diagnostics));
    return std::move(*out.value);
}

core::Result<Domain> parseDomainFile(const std::string& path) {
    auto text = core::readTextFile(path, 64u << 20);
    if (!text) return core::fail(text.error());
    return parseDomain(*text, path);
}

core::Result<Problem> parseProblemFile(const std::string& path, const Domain& domain) {
    auto text = core::readTextFile(path, 64u << 20);
    if (!text) return core::fail(text.error());
    return parseProblem(*text, path, domain);
}

} // namespace ts::pddl
