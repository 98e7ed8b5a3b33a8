// SPDX-License-Identifier: Apache-2.0
#include "pddl/writer.h"

#include <sstream>

namespace ts::pddl {
namespace {

std::string typeText(const std::vector<std::string>& types) {
    if (types.size() == 1) return types[0];
    std::string s = "(either";
    for (const auto& t : types)
        s += " " + t;
    return s + ")";
}

bool isObject(const std::vector<std::string>& types) {
    return types.size() == 1 && types[0] == "object";
}

/// "a b - t c - u d": consecutive names of the same type share one "- type"; a trailing
/// group of type object is printed without a type, earlier ones say "- object".
std::string typedList(const std::vector<TypedName>& list) {
    std::string out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (i) out += ' ';
        out += list[i].name;
        const bool lastOfGroup = i + 1 == list.size() || list[i + 1].types != list[i].types;
        if (!lastOfGroup) continue;
        if (isObject(list[i].types) && i + 1 == list.size()) continue;
        out += " - " + typeText(list[i].types);
    }
    return out;
}

std::string termList(const std::vector<Term>& terms) {
    std::string out;
    for (const auto& t : terms)
        out += " " + t.name;
    return out;
}

void condition(std::ostringstream& out, const Condition& c, int indent) {
    const std::string pad(std::size_t(indent), ' ');
    switch (c.kind) {
    case Condition::Kind::Atom: out << writeAtom(c.atom); return;
    case Condition::Kind::Not:
        out << "(not ";
        condition(out, c.children.at(0), indent + 5);
        out << ")";
        return;
    case Condition::Kind::And:
    case Condition::Kind::Or: {
        out << (c.kind == Condition::Kind::And ? "(and" : "(or");
        const bool multiline = c.children.size() > 1;
        for (const auto& ch : c.children) {
            if (multiline)
                out << "\n" << pad << "  ";
            else
                out << " ";
            condition(out, ch, indent + 2);
        }
        out << ")";
        return;
    }
    case Condition::Kind::Imply:
        out << "(imply ";
        condition(out, c.children.at(0), indent + 7);
        out << "\n" << pad << "       ";
        condition(out, c.children.at(1), indent + 7);
        out << ")";
        return;
    case Condition::Kind::Exists:
    case Condition::Kind::Forall:
        out << (c.kind == Condition::Kind::Exists ? "(exists (" : "(forall (")
            << typedList(c.variables) << ")\n"
            << pad << "  ";
        condition(out, c.children.at(0), indent + 2);
        out << ")";
        return;
    }
}

void effect(std::ostringstream& out, const Effect& e, int indent) {
    const std::string pad(std::size_t(indent), ' ');
    switch (e.kind) {
    case Effect::Kind::Add: out << writeAtom(e.atom); return;
    case Effect::Kind::Delete: out << "(not " << writeAtom(e.atom) << ")"; return;
    case Effect::Kind::And: {
        out << "(and";
        const bool multiline = e.children.size() > 1;
        for (const auto& ch : e.children) {
            if (multiline)
                out << "\n" << pad << "  ";
            else
                out << " ";
            effect(out, ch, indent + 2);
        }
        out << ")";
        return;
    }
    case Effect::Kind::Forall:
        out << "(forall (" << typedList(e.variables) << ")\n" << pad << "  ";
        effect(out, e.children.at(0), indent + 2);
        out << ")";
        return;
    case Effect::Kind::When:
        out << "(when ";
        condition(out, e.condition, indent + 6);
        out << "\n" << pad << "      ";
        effect(out, e.children.at(0), indent + 6);
        out << ")";
        return;
    case Effect::Kind::IncreaseCost:
        out << "(increase (total-cost) ";
        if (e.cost.isNumber)
            out << e.cost.number;
        else
            out << writeAtom(e.cost.function);
        out << ")";
        return;
    }
}

void requirements(std::ostringstream& out, const std::vector<std::string>& reqs) {
    if (reqs.empty()) return;
    out << "  (:requirements";
    for (const auto& r : reqs)
        out << " :" << r;
    out << ")\n";
}

} // namespace

std::string writeAtom(const Atom& atom) {
    return "(" + atom.predicate + termList(atom.args) + ")";
}

std::string writeCondition(const Condition& c) {
    std::ostringstream out;
    condition(out, c, 0);
    return out.str();
}

std::string writeEffect(const Effect& e) {
    std::ostringstream out;
    effect(out, e, 0);
    return out.str();
}

std::string writeDomain(const Domain& d) {
    std::ostringstream out;
    out << "(define (domain " << d.name << ")\n";
    requirements(out, d.requirements);
    if (!d.types.empty()) {
        std::vector<TypedName> list;
        for (const auto& t : d.types)
            list.push_back({t.name, t.parents, t.pos});
        out << "  (:types " << typedList(list) << ")\n";
    }
    if (!d.constants.empty()) out << "  (:constants " << typedList(d.constants) << ")\n";
    if (!d.predicates.empty()) {
        out << "  (:predicates";
        for (const auto& p : d.predicates) {
            out << "\n    (" << p.name;
            if (!p.params.empty()) out << " " << typedList(p.params);
            out << ")";
        }
        out << ")\n";
    }
    if (!d.functions.empty()) {
        out << "  (:functions";
        for (const auto& f : d.functions) {
            out << "\n    (" << f.name;
            if (!f.params.empty()) out << " " << typedList(f.params);
            out << ") - number";
        }
        out << ")\n";
    }
    for (const auto& ax : d.axioms) {
        out << "  (:derived (" << ax.predicate;
        if (!ax.params.empty()) out << " " << typedList(ax.params);
        out << ")\n    ";
        condition(out, ax.body, 4);
        out << ")\n";
    }
    for (const auto& a : d.actions) {
        out << "  (:action " << a.name << "\n    :parameters (" << typedList(a.params) << ")";
        if (a.hasPrecondition) {
            out << "\n    :precondition ";
            condition(out, a.precondition, 6);
        }
        if (a.hasEffect) {
            out << "\n    :effect ";
            effect(out, a.effect, 6);
        }
        out << ")\n";
    }
    out << ")\n";
    return out.str();
}

std::string writeProblem(const Problem& p) {
    std::ostringstream out;
    out << "(define (problem " << p.name << ")\n  (:domain " << p.domainName << ")\n";
    requirements(out, p.requirements);
    if (!p.objects.empty()) out << "  (:objects " << typedList(p.objects) << ")\n";
    out << "  (:init";
    for (const auto& a : p.init)
        out << "\n    " << writeAtom(a);
    for (const auto& n : p.numericInit)
        out << "\n    (= " << writeAtom(n.function) << " " << n.value << ")";
    out << ")\n";
    if (p.hasGoal) {
        out << "  (:goal ";
        condition(out, p.goal, 4);
        out << ")\n";
    }
    if (p.minimizeTotalCost) out << "  (:metric minimize (total-cost))\n";
    out << ")\n";
    return out.str();
}

} // namespace ts::pddl
