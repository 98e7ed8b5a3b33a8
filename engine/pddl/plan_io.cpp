// SPDX-License-Identifier: Apache-2.0
#include "pddl/plan_io.h"

#include <cctype>

#include "core/text_file.h"

namespace ts::pddl {
namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (auto& c : out)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

} // namespace

std::string PlanStep::toString() const {
    std::string s = "(" + action;
    for (const auto& a : args)
        s += " " + a;
    return s + ")";
}

core::Result<std::vector<PlanStep>> parsePlan(std::string_view text, const std::string& fileName) {
    std::vector<PlanStep> plan;
    int lineNo = 0;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        ++lineNo;
        start = end + 1;
        if (auto semi = line.find(';'); semi != std::string_view::npos) line = line.substr(0, semi);
        std::size_t i = 0;
        auto skip = [&] {
            while (i < line.size() && isSpace(line[i]))
                ++i;
        };
        skip();
        if (i == line.size()) {
            if (end == text.size()) break;
            continue;
        }
        auto err = [&](const std::string& msg) {
            return core::fail(core::badInput(msg, {fileName, lineNo, int(i) + 1}));
        };
        // Optional "12:" / "12.000:" label.
        if (std::isdigit(static_cast<unsigned char>(line[i]))) {
            std::size_t j = i;
            while (j < line.size() &&
                   (std::isdigit(static_cast<unsigned char>(line[j])) || line[j] == '.'))
                ++j;
            if (j < line.size() && line[j] == ':') {
                i = j + 1;
                skip();
            }
        }
        if (i >= line.size() || line[i] != '(') return err("expected '(' starting a plan step");
        ++i;
        std::vector<std::string> words;
        while (true) {
            skip();
            if (i >= line.size()) return err("expected ')' closing the plan step");
            if (line[i] == ')') {
                ++i;
                break;
            }
            if (line[i] == '(') return err("unexpected '(' inside a plan step");
            std::size_t j = i;
            while (j < line.size() && !isSpace(line[j]) && line[j] != ')' && line[j] != '(')
                ++j;
            words.push_back(lower(line.substr(i, j - i)));
            i = j;
        }
        if (words.empty()) return err("empty plan step '()'");
        skip();
        if (i < line.size() && line[i] == '[') {
            auto close = line.find(']', i);
            if (close == std::string_view::npos) return err("expected ']'");
            i = close + 1;
            skip();
        }
        if (i < line.size()) return err("unexpected text after the plan step");
        PlanStep step;
        step.action = words[0];
        step.args.assign(words.begin() + 1, words.end());
        step.line = lineNo;
        plan.push_back(std::move(step));
        if (end == text.size()) break;
    }
    return plan;
}

core::Result<std::vector<PlanStep>> readPlanFile(const std::string& path) {
    auto text = core::readTextFile(path, 64u << 20);
    if (!text) return core::fail(text.error());
    return parsePlan(*text, path);
}

core::Result<PlanStep> parseStep(std::string_view text) {
    auto plan = parsePlan(text, "<action>");
    if (!plan) return core::fail(plan.error());
    if (plan->size() != 1) return core::fail(core::badInput("expected exactly one action"));
    return plan->front();
}

std::string writePlan(const std::vector<PlanStep>& plan, std::int64_t cost, bool unitCost) {
    std::string out;
    for (const auto& s : plan)
        out += s.toString() + "\n";
    out += "; cost = " + std::to_string(cost) + (unitCost ? " (unit cost)\n" : " (general cost)\n");
    return out;
}

} // namespace ts::pddl
