// SPDX-License-Identifier: Apache-2.0
#include "tamp/symbolic_state.h"

#include "world/pddl_safe_name.h"

#include <algorithm>
#include <cctype>

namespace ts::tamp {
namespace {

using Type = SymbolicState::Type;

std::vector<std::string> tokens(std::string_view text) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
            if (!cur.empty()) out.push_back(std::move(cur));
            cur.clear();
            if (c == '(' || c == ')') out.emplace_back(1, c);
        } else {
            cur += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
    }
    if (!cur.empty()) out.push_back(std::move(cur));
    return out;
}

const char* typeName(Type t) {
    switch (t) {
    case Type::Item: return "item";
    case Type::Arm: return "arm";
    case Type::ArmPos: return "arm_pos";
    case Type::BasePos: return "base_pos";
    }
    return "?";
}

} // namespace

std::string Atom::toString() const {
    std::string s = "(" + predicate;
    for (const auto& a : args)
        s += " " + a;
    s += ")";
    return positive ? s : "(not " + s + ")";
}

core::Result<Atom> parseAtom(std::string_view text) {
    auto t = tokens(text);
    Atom atom;
    std::size_t i = 0, end = t.size();
    auto bad = [&](const std::string& why) {
        return core::fail(
            core::badInput("malformed goal atom '" + std::string(text) + "': " + why));
    };
    if (end == 0) return bad("empty");
    if (t[0] == "(") {
        if (t[end - 1] != ")") return bad("missing ')'");
        i = 1;
        --end;
        if (i < end && t[i] == "not") {
            atom.positive = false;
            ++i;
            if (i >= end || t[i] != "(" || t[end - 1] != ")") return bad("expected (not (p ...))");
            ++i;
            --end;
        }
    }
    if (i >= end) return bad("no predicate");
    for (std::size_t k = i; k < end; ++k)
        if (t[k] == "(" || t[k] == ")") return bad("nested parentheses");
    atom.predicate = t[i];
    atom.args.assign(t.begin() + static_cast<std::ptrdiff_t>(i + 1),
                     t.begin() + static_cast<std::ptrdiff_t>(end));
    return atom;
}

std::string ActionCall::toString() const {
    std::string s = "(" + name;
    for (const auto& a : args)
        s += " " + a;
    return s + ")";
}

const std::string& ActionCall::arg(std::size_t i) const {
    static const std::string empty;
    return i < args.size() ? args[i] : empty;
}

core::Result<ActionCall> parseActionCall(std::string_view text) {
    auto atom = parseAtom(text);
    if (!atom) return std::unexpected(atom.error());
    if (!atom->positive)
        return core::fail(core::badInput("malformed plan step '" + std::string(text) + "'"));
    return ActionCall{atom->predicate, atom->args};
}

std::string pddlName(std::string_view name) {
    return world::pddlSafeName(name);
}

const std::map<std::string, std::vector<Type>>& domainPredicates() {
    // attached_to's second argument is a support (an item or the arm); the check in
    // validateGoal special-cases it.
    static const std::map<std::string, std::vector<Type>> m{
        {"base_path", {Type::BasePos, Type::BasePos}},
        {"arm_at", {Type::ArmPos}},
        {"base_at", {Type::BasePos}},
        {"free", {Type::Arm}},
        {"attached_to", {Type::Item, Type::Item}},
        {"base_close_to", {Type::Item, Type::BasePos}},
        {"obj_at", {Type::Item, Type::ArmPos}},
        {"free_pos", {Type::Item, Type::ArmPos}},
        {"graspable", {Type::Item}},
        {"arm_conf", {Type::ArmPos}},
        {"block", {Type::Item, Type::Item, Type::ArmPos, Type::ArmPos}},
    };
    return m;
}

core::Status SymbolicState::addObject(const std::string& name, Type type) {
    if (name.empty() || pddlName(name) != name)
        return core::fail(core::badInput("'" + name + "' is not a valid PDDL object name"));
    if (types_.contains(name) || name == kUpPos || name == kIkBase)
        return core::fail(core::badInput("duplicate PDDL object '" + name + "'"));
    types_[name] = type;
    return {};
}

core::Status SymbolicState::addItem(const std::string& name, bool graspable, bool support) {
    if (auto s = addObject(name, Type::Item); !s) return s;
    items_.push_back(name);
    if (graspable) graspable_.insert(name);
    if (support) {
        supports_.push_back(name);
        supportSet_.insert(name);
    }
    return {};
}

core::Status SymbolicState::addArm(const std::string& name) {
    if (auto s = addObject(name, Type::Arm); !s) return s;
    arms_.push_back(name);
    return {};
}

core::Status SymbolicState::addArmPos(const std::string& name, ArmPosInfo info) {
    if (auto s = addObject(name, Type::ArmPos); !s) return s;
    armPosOrder_.push_back(name);
    armPos_[name] = std::move(info);
    return {};
}

core::Status SymbolicState::addBasePos(const std::string& name, BasePosInfo info) {
    if (auto s = addObject(name, Type::BasePos); !s) return s;
    basePosOrder_.push_back(name);
    basePos_[name] = std::move(info);
    return {};
}

bool SymbolicState::hasObject(const std::string& name) const {
    return types_.contains(name) || name == kUpPos || name == kIkBase;
}

std::optional<Type> SymbolicState::typeOf(const std::string& name) const {
    if (name == kUpPos) return Type::ArmPos;
    if (name == kIkBase) return Type::BasePos;
    auto it = types_.find(name);
    if (it == types_.end()) return std::nullopt;
    return it->second;
}

bool SymbolicState::isGraspable(const std::string& item) const {
    return graspable_.contains(item);
}
bool SymbolicState::isSupport(const std::string& item) const {
    return supportSet_.contains(item);
}

const ArmPosInfo* SymbolicState::armPos(const std::string& name) const {
    auto it = armPos_.find(name);
    return it == armPos_.end() ? nullptr : &it->second;
}

const BasePosInfo* SymbolicState::basePos(const std::string& name) const {
    auto it = basePos_.find(name);
    return it == basePos_.end() ? nullptr : &it->second;
}

void SymbolicState::setBasePose(const std::string& name, BasePose pose) {
    basePos_[name].pose = pose;
}

std::string SymbolicState::freshName(const std::string& stem) const {
    for (int n = 0;; ++n) {
        std::string candidate = stem + std::to_string(n);
        if (!hasObject(candidate)) return candidate;
    }
}

bool SymbolicState::defaultTrue(const std::string& predicate) {
    return predicate == "base_path" || predicate == "base_close_to";
}

bool SymbolicState::inDefaultDomain(const Atom& a) const {
    if (a.predicate == "base_path")
        return a.args.size() == 2 && typeOf(a.args[0]) == Type::BasePos &&
               typeOf(a.args[1]) == Type::BasePos;
    if (a.predicate == "base_close_to")
        return a.args.size() == 2 && isSupport(a.args[0]) && typeOf(a.args[1]) == Type::BasePos;
    return false;
}

void SymbolicState::set(const Atom& atom, bool value) {
    Atom a = atom.positiveAtom();
    if (defaultTrue(a.predicate)) {
        if (value)
            falsified_.erase(a);
        else
            falsified_.insert(a);
        return;
    }
    if (value)
        facts_.insert(a);
    else
        facts_.erase(a);
}

bool SymbolicState::holds(const Atom& atom) const {
    Atom a = atom.positiveAtom();
    bool v = defaultTrue(a.predicate) ? inDefaultDomain(a) && !falsified_.contains(a)
                                      : facts_.contains(a);
    return atom.positive ? v : !v;
}

std::vector<Atom> SymbolicState::trueFacts() const {
    std::vector<Atom> out(facts_.begin(), facts_.end());
    std::vector<std::string> bases{kIkBase};
    bases.insert(bases.end(), basePosOrder_.begin(), basePosOrder_.end());
    for (const auto& a : bases)
        for (const auto& b : bases) {
            Atom f{"base_path", {a, b}};
            if (!falsified_.contains(f)) out.push_back(std::move(f));
        }
    for (const auto& s : supports_)
        for (const auto& b : bases) {
            Atom f{"base_close_to", {s, b}};
            if (!falsified_.contains(f)) out.push_back(std::move(f));
        }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<Atom> SymbolicState::learnedFacts() const {
    std::vector<Atom> out = blockFacts();
    for (const auto& f : falsified_)
        out.push_back(Atom{f.predicate, f.args, false});
    return out;
}

std::vector<Atom> SymbolicState::blockFacts() const {
    std::vector<Atom> out;
    for (const auto& f : facts_)
        if (f.predicate == "block") out.push_back(f);
    return out;
}

void SymbolicState::clearBlocks() {
    std::erase_if(facts_, [](const Atom& f) { return f.predicate == "block"; });
}

void SymbolicState::resetBaseFacts(const std::string& base) {
    std::erase_if(falsified_, [&](const Atom& f) {
        return std::find(f.args.begin(), f.args.end(), base) != f.args.end();
    });
}

namespace {
// The second argument of the first fact (predicate first second): facts_ is ordered by
// predicate, then arguments, so (predicate first) sorts right before all of them. O(log n)
// instead of a scan of every fact (stacks of thousands of items call this per item).
std::string secondArgument(const std::set<Atom>& facts, const char* predicate,
                           const std::string& first) {
    auto it = facts.lower_bound(Atom{predicate, {first}});
    if (it != facts.end() && it->predicate == predicate && it->args.size() == 2 &&
        it->args[0] == first)
        return it->args[1];
    return {};
}
} // namespace

std::string SymbolicState::supportOf(const std::string& item) const {
    return secondArgument(facts_, "attached_to", item);
}

std::string SymbolicState::positionOf(const std::string& item) const {
    return secondArgument(facts_, "obj_at", item);
}

std::string SymbolicState::currentBase() const {
    for (const auto& f : facts_)
        if (f.predicate == "base_at") return f.args[0];
    return {};
}

std::string SymbolicState::currentArmPos() const {
    for (const auto& f : facts_)
        if (f.predicate == "arm_at") return f.args[0];
    return {};
}

std::vector<std::pair<std::string, std::string>>
SymbolicState::itemsOn(const std::string& support) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& item : items_)
        if (supportOf(item) == support) out.emplace_back(item, positionOf(item));
    return out;
}

std::map<std::string, std::vector<std::pair<std::string, std::string>>>
SymbolicState::itemsBySupport() const {
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> out;
    for (const auto& item : items_)
        if (std::string s = supportOf(item); !s.empty())
            out[s].emplace_back(item, positionOf(item));
    return out;
}

std::vector<std::string> SymbolicState::freePositions(const std::string& support) const {
    // The (free_pos support p) facts of known positions, in position order: a range of the
    // ordered fact set instead of one lookup per position object.
    std::vector<std::string> out;
    for (auto it = facts_.lower_bound(Atom{"free_pos", {support}});
         it != facts_.end() && it->predicate == "free_pos" && !it->args.empty() &&
         it->args[0] == support;
         ++it)
        if (it->args.size() == 2 && armPos_.contains(it->args[1])) out.push_back(it->args[1]);
    if (out.size() > 1)
        std::ranges::sort(out, {}, [&](const std::string& p) {
            return std::ranges::find(armPosOrder_, p) - armPosOrder_.begin();
        });
    return out;
}

core::Status SymbolicState::apply(const ActionCall& c) {
    auto need = [&](const Atom& a) -> core::Status {
        if (holds(a)) return {};
        return core::fail(core::badInput("precondition " + a.toString() + " of " + c.toString() +
                                         " does not hold"));
    };
    auto arity = [&](std::size_t n) -> core::Status {
        if (c.args.size() == n) return {};
        return core::fail(core::badInput("action " + c.toString() + " has " +
                                         std::to_string(c.args.size()) + " arguments, expected " +
                                         std::to_string(n)));
    };
    if (c.name == "pick" || c.name == "place") {
        if (auto s = arity(6); !s) return s;
        const auto &obj = c.args[0], &ref = c.args[1], &tool = c.args[2], &pos = c.args[3],
                   &arm = c.args[4], &base = c.args[5];
        bool pick = c.name == "pick";
        std::vector<Atom> pre{
            {"arm_at", {arm}}, {"base_at", {base}}, {"base_close_to", {ref, base}}};
        if (pick) {
            pre.push_back({"graspable", {obj}});
            pre.push_back({"free", {tool}});
            pre.push_back({"attached_to", {obj, ref}});
            pre.push_back({"obj_at", {obj, pos}});
        } else {
            pre.push_back({"free", {tool}, false});
            pre.push_back({"attached_to", {obj, tool}});
            pre.push_back({"free_pos", {ref, pos}});
        }
        for (const auto& a : pre)
            if (auto s = need(a); !s) return s;
        for (const auto& [other, otherPos] : itemsOn(ref)) {
            if (otherPos.empty()) continue;
            if (auto s = need(Atom{"block", {other, obj, otherPos, pos}, false}); !s) return s;
            if (!pick)
                if (auto s = need(Atom{"block", {obj, other, pos, otherPos}, false}); !s) return s;
        }
        if (pick) {
            set({"attached_to", {obj, tool}}, true);
            set({"attached_to", {obj, ref}}, false);
            set({"obj_at", {obj, pos}}, false);
            set({"free", {tool}}, false);
        } else {
            set({"free", {tool}}, true);
            set({"attached_to", {obj, ref}}, true);
            set({"attached_to", {obj, tool}}, false);
            set({"obj_at", {obj, pos}}, true);
            set({"free_pos", {ref, pos}}, false);
        }
        set({"arm_at", {arm}}, false);
        set({"arm_at", {kUpPos}}, true);
        set({"base_at", {base}}, false);
        set({"base_at", {kIkBase}}, true);
        return {};
    }
    if (c.name == "move_base") {
        if (auto s = arity(2); !s) return s;
        if (auto s = need({"base_path", {c.args[0], c.args[1]}}); !s) return s;
        if (auto s = need({"base_at", {c.args[0]}}); !s) return s;
        set({"base_at", {c.args[0]}}, false);
        set({"base_at", {c.args[1]}}, true);
        return {};
    }
    if (c.name == "move_arm") {
        if (auto s = arity(2); !s) return s;
        if (auto s = need({"arm_at", {c.args[0]}}); !s) return s;
        if (auto s = need({"arm_conf", {c.args[1]}}); !s) return s;
        set({"arm_at", {c.args[0]}}, false);
        set({"arm_at", {c.args[1]}}, true);
        return {};
    }
    return core::fail(
        core::badInput("unknown action '" + c.name + "' in plan step " + c.toString()));
}

core::Status SymbolicState::validateGoal(const std::vector<Atom>& goal) const {
    if (goal.empty()) return core::fail(core::badInput("the goal is empty"));
    for (const auto& a : goal) {
        auto it = domainPredicates().find(a.predicate);
        if (it == domainPredicates().end())
            return core::fail(core::badInput("goal " + a.toString() + ": unknown predicate '" +
                                             a.predicate + "'"));
        if (it->second.size() != a.args.size())
            return core::fail(core::badInput("goal " + a.toString() + ": '" + a.predicate +
                                             "' takes " + std::to_string(it->second.size()) +
                                             " arguments"));
        for (std::size_t i = 0; i < a.args.size(); ++i) {
            auto t = typeOf(a.args[i]);
            if (!t)
                return core::fail(core::badInput("goal " + a.toString() + ": unknown object '" +
                                                 a.args[i] + "'"));
            bool ok =
                *t == it->second[i] || (a.predicate == "attached_to" && i == 1 && *t == Type::Arm);
            if (!ok)
                return core::fail(core::badInput("goal " + a.toString() + ": '" + a.args[i] +
                                                 "' is " + typeName(*t) + ", expected " +
                                                 typeName(it->second[i])));
        }
    }
    return {};
}

bool SymbolicState::goalHolds(const std::vector<Atom>& goal) const {
    return std::all_of(goal.begin(), goal.end(), [&](const Atom& a) { return holds(a); });
}

std::string SymbolicState::problemText(const std::vector<Atom>& goal,
                                       const std::string& problemName, bool relevantOnly) const {
    // Objects left out (relevantOnly): graspable items outside the closure below and the
    // positions only they occupy.
    std::set<std::string> dropped;
    if (relevantOnly) {
        std::set<std::string> keep;
        for (const auto& it : items_)
            if (!graspable_.contains(it)) keep.insert(it);
        auto mention = [&](const Atom& a) {
            for (const auto& x : a.args)
                if (types_.contains(x) && types_.at(x) == Type::Item) keep.insert(x);
        };
        for (const auto& g : goal)
            mention(g);
        for (const auto& f : facts_) {
            if (f.predicate == "block") mention(f);
            if (f.predicate == "attached_to" && f.args.size() == 2 && types_.contains(f.args[1]) &&
                types_.at(f.args[1]) == Type::Arm)
                keep.insert(f.args[0]);
        }
        // Stacks: an item resting on a kept graspable item, and what a kept item rests on.
        for (bool grew = true; grew;) {
            grew = false;
            for (const auto& f : facts_) {
                if (f.predicate != "attached_to" || f.args.size() != 2) continue;
                const std::string &x = f.args[0], &y = f.args[1];
                const bool onKept = keep.contains(y) && graspable_.contains(y);
                const bool keptOn =
                    keep.contains(x) && types_.contains(y) && types_.at(y) == Type::Item;
                if (onKept && !keep.contains(x)) grew = keep.insert(x).second || grew;
                if (keptOn && !keep.contains(y)) grew = keep.insert(y).second || grew;
            }
        }
        std::set<std::string> keptPositions;
        for (const auto& f : facts_)
            if (f.predicate == "obj_at" && f.args.size() == 2 && keep.contains(f.args[0]))
                keptPositions.insert(f.args[1]);
        for (const auto& it : items_)
            if (!keep.contains(it)) dropped.insert(it);
        for (const auto& f : facts_)
            if (f.predicate == "obj_at" && f.args.size() == 2 && dropped.contains(f.args[0]) &&
                !keptPositions.contains(f.args[1]))
                dropped.insert(f.args[1]);
    }
    auto kept = [&](const std::vector<std::string>& names) {
        std::vector<std::string> out;
        for (const auto& n : names)
            if (!dropped.contains(n)) out.push_back(n);
        return out;
    };
    std::string s = "(define (problem " + problemName + ")\n  (:domain tiago)\n  (:objects";
    auto group = [&](const std::vector<std::string>& names, const char* type) {
        if (names.empty()) return;
        s += "\n   ";
        std::size_t col = 3;
        for (const auto& n : names) {
            if (col + n.size() > 90) {
                s += "\n   ";
                col = 3;
            }
            s += " " + n;
            col += n.size() + 1;
        }
        s += std::string(" - ") + type;
    };
    group(kept(items_), "item");
    group(arms_, "arm");
    group(kept(armPosOrder_), "arm_pos");
    group(basePosOrder_, "base_pos");
    s += ")\n  (:init";
    for (const auto& f : trueFacts()) {
        if (std::any_of(f.args.begin(), f.args.end(),
                        [&](const std::string& a) { return dropped.contains(a); }))
            continue;
        s += "\n    " + f.toString();
    }
    s += ")\n  (:goal (and";
    for (const auto& g : goal)
        s += "\n    " + g.toString();
    s += ")))\n";
    return s;
}

} // namespace ts::tamp
