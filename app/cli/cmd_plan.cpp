// SPDX-License-Identifier: Apache-2.0
// `tamp plan` and `tamp validate`: the PDDL planners and the lifted plan validator on
// domain/problem files, with IPC plan output, statistics, JSON and the exit-code contract.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "cli.h"
#include "core/cancel.h"
#include "core/json.h"
#include "core/text_file.h"
#include "pddl/diagnostics.h"
#include "pddl/grounder.h"
#include "pddl/parser.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/validator.h"

namespace ts::cli {
namespace {

/// The parser's documented file size limit.
constexpr std::size_t kMaxPddlBytes = 64u << 20;

struct Inputs {
    pddl::Domain domain;
    pddl::Problem problem;
};

/// With --json, bad input still prints one JSON object on standard output (the human
/// message goes to stderr as always).
void printBadInputJson(bool json, const std::string& message, const char* status = "bad-input") {
    if (json)
        std::printf("%s\n", core::dumpJson({{"status", status}, {"message", message}}).c_str());
}

/// The same for an engine error, its status from the error code.
void printErrorJson(bool json, const core::Error& e) {
    const char* status = "error";
    switch (e.code) {
    case core::ErrorCode::BadInput:
    case core::ErrorCode::NotFound:
    case core::ErrorCode::Io: status = "bad-input"; break;
    case core::ErrorCode::Limit: status = "timeout"; break;
    case core::ErrorCode::Cancelled: status = "cancelled"; break;
    case core::ErrorCode::Unsolvable: status = "unsolvable"; break;
    case core::ErrorCode::Internal: status = "internal-error"; break;
    }
    printBadInputJson(json, e.format(), status);
}

/// Reads and parses both files. On failure prints every diagnostic (or the read error)
/// and returns the exit code in `exitCode` (and, with `json`, a bad-input object).
std::optional<Inputs> loadInputs(const std::string& command, const std::string& domainPath,
                                 const std::string& problemPath, int& exitCode, bool json = false) {
    auto fail = [&](const core::Error& e) {
        exitCode = reportError(command, e);
        printErrorJson(json, e);
        return std::nullopt;
    };
    auto diagnostics = [&](const auto& list) {
        std::fputs(pddl::formatAll(list).c_str(), stderr);
        exitCode = kExitBadInput;
        std::string first = list.front().format();
        if (list.size() > 1) first += " (and " + std::to_string(list.size() - 1) + " more)";
        printBadInputJson(json, first);
        return std::nullopt;
    };
    auto domainText = core::readTextFile(domainPath, kMaxPddlBytes);
    if (!domainText) return fail(domainText.error());
    auto problemText = core::readTextFile(problemPath, kMaxPddlBytes);
    if (!problemText) return fail(problemText.error());
    auto domain = pddl::parseDomainAll(*domainText, domainPath);
    if (!domain.ok()) {
        if (domain.diagnostics.empty())
            return fail(core::internalError("the domain parser gave no result and no diagnostic"));
        return diagnostics(domain.diagnostics);
    }
    for (const auto& w : domain.value->warnings)
        std::fprintf(stderr, "tamp %s: warning: %s\n", command.c_str(), w.format().c_str());
    auto problem = pddl::parseProblemAll(*problemText, problemPath, *domain.value);
    if (!problem.ok()) {
        if (problem.diagnostics.empty())
            return fail(core::internalError("the problem parser gave no result and no diagnostic"));
        return diagnostics(problem.diagnostics);
    }
    for (const auto& w : problem.value->warnings)
        std::fprintf(stderr, "tamp %s: warning: %s\n", command.c_str(), w.format().c_str());
    return Inputs{std::move(*domain.value), std::move(*problem.value)};
}

std::optional<pddl::PlannerKind> plannerFromName(const std::string& name) {
    if (name == "ff") return pddl::PlannerKind::FF;
    if (name == "astar") return pddl::PlannerKind::AStar;
    if (name == "auto") return pddl::PlannerKind::Auto;
    if (name == "lama") return pddl::PlannerKind::Lama;
    return std::nullopt;
}

std::optional<pddl::HeuristicKind> heuristicFromName(const std::string& name) {
    if (name == "lmcut") return pddl::HeuristicKind::LmCut;
    if (name == "hmax") return pddl::HeuristicKind::HMax;
    if (name == "blind") return pddl::HeuristicKind::Blind;
    return std::nullopt;
}

int exitFor(pddl::SearchStatus status) {
    switch (status) {
    case pddl::SearchStatus::Solved: return kExitOk;
    case pddl::SearchStatus::Unsolvable: return kExitUnsolvable;
    case pddl::SearchStatus::Timeout:
    case pddl::SearchStatus::MemoryLimit: return kExitLimit;
    case pddl::SearchStatus::Cancelled: return kExitCancelled;
    }
    return kExitInternal;
}

std::string statusSentence(const pddl::SearchResult& r, const pddl::SearchOptions& o) {
    switch (r.status) {
    case pddl::SearchStatus::Solved: return "solved";
    case pddl::SearchStatus::Unsolvable: return "no plan exists: the search space was exhausted";
    case pddl::SearchStatus::Timeout: {
        char buf[96];
        std::snprintf(buf, sizeof buf, "time limit of %g s reached after %.3f s of search",
                      o.timeoutSeconds, r.stats.seconds);
        return buf;
    }
    case pddl::SearchStatus::MemoryLimit:
        return "memory limit of " + std::to_string(o.memoryLimitMB) + " MB reached";
    case pddl::SearchStatus::Cancelled: return "cancelled";
    }
    return "unknown search status";
}

struct PlanSettings {
    pddl::SearchOptions search;
    std::optional<std::string> out;
    bool json = false;
};

/// With --anytime and no --timeout: the improvement loop's time limit.
constexpr double kAnytimeDefaultSeconds = 10.0;

/// --anytime: every plan found, validated, written to OUT.1, OUT.2, ... with --out and
/// printed on standard output (without --json) as it comes.
struct AnytimeOutput {
    std::vector<std::string> files;
    std::optional<int> failure; ///< an exit code: a plan failed validation or writing
};

core::Json anytimeJson(const pddl::SearchResult& r, const AnytimeOutput& output) {
    core::Json list = core::Json::array();
    for (std::size_t i = 0; i < r.improvements.size(); ++i) {
        const auto& m = r.improvements[i];
        core::Json plan = {
            {"cost", m.cost}, {"length", m.length}, {"seconds", m.seconds}, {"weight", m.weight}};
        if (i < output.files.size() && !output.files[i].empty()) plan["file"] = output.files[i];
        list.push_back(std::move(plan));
    }
    return list;
}

/// Reads the options; on a bad value prints one line and returns nullopt.
std::optional<PlanSettings> readSettings(const ParsedArgs& args) {
    PlanSettings s;
    s.json = args.has("json");
    s.out = args.value("out");
    s.search.optimal = args.has("optimal");
    const std::string plannerName = args.valueOr("planner", s.search.optimal ? "auto" : "ff");
    auto planner = plannerFromName(plannerName);
    if (!planner) {
        reportError("plan", core::badInput("--planner expects ff, astar, auto or lama, got '" +
                                           plannerName + "'"));
        return std::nullopt;
    }
    s.search.planner = *planner;
    const std::string heuristicName = args.valueOr("heuristic", "lmcut");
    auto heuristic = heuristicFromName(heuristicName);
    if (!heuristic) {
        reportError("plan", core::badInput("--heuristic expects lmcut, hmax or blind, got '" +
                                           heuristicName + "'"));
        return std::nullopt;
    }
    s.search.heuristic = *heuristic;
    auto timeout = args.seconds("timeout", 0.0);
    if (!timeout) return std::nullopt;
    s.search.timeoutSeconds = *timeout;
    s.search.anytime = args.has("anytime");
    if (s.search.anytime && !args.has("timeout")) s.search.timeoutSeconds = kAnytimeDefaultSeconds;
    auto memory = args.integer("memory", 0);
    if (!memory) return std::nullopt;
    if (*memory < 0) {
        reportError("plan", core::badInput("--memory must be a non-negative number of MB "
                                           "(0: no limit)"));
        return std::nullopt;
    }
    s.search.memoryLimitMB = static_cast<std::size_t>(*memory);
    if (s.out && s.out->empty()) {
        reportError("plan", core::badInput("--out expects a file name"));
        return std::nullopt;
    }
    s.search.cancel = interruptToken();
    return s;
}

std::string statsComments(const PlanSettings& s, const pddl::GroundTask& task,
                          const pddl::SearchResult& r) {
    std::string o;
    char buf[256];
    auto line = [&](const char* fmt, auto... v) {
        std::snprintf(buf, sizeof buf, fmt, v...);
        o += buf;
        o += '\n';
    };
    const bool astar =
        s.search.planner == pddl::PlannerKind::AStar || s.search.planner == pddl::PlannerKind::Auto;
    line("; planner: %s%s%s%s, engine: %s", pddl::toString(s.search.planner), astar ? " (" : "",
         astar ? pddl::toString(s.search.heuristic) : "", astar ? ")" : "",
         r.stats.engine.empty() ? "-" : r.stats.engine.c_str());
    line("; ground actions: %zu", task.stats.actions);
    line("; facts: %zu", task.stats.facts);
    line("; grounding: %.3f s", task.stats.seconds);
    line("; search: %.3f s", r.stats.seconds);
    line("; expanded: %llu", static_cast<unsigned long long>(r.stats.expanded));
    line("; evaluated: %llu", static_cast<unsigned long long>(r.stats.evaluated));
    line("; generated: %llu", static_cast<unsigned long long>(r.stats.generated));
    line("; search memory: %.1f MB", static_cast<double>(r.stats.memoryBytes) / (1024.0 * 1024.0));
    if (r.status == pddl::SearchStatus::Solved) {
        line("; plan length: %zu", r.plan.size());
        line("; cost: %lld", static_cast<long long>(r.cost));
        line("; proved optimal: %s", r.provedOptimal ? "yes" : "no");
    }
    return o;
}

std::string planJson(const PlanSettings& s, const pddl::GroundTask& task,
                     const pddl::SearchResult& r, const std::vector<pddl::PlanStep>& steps,
                     const std::optional<pddl::ValidationReport>& report,
                     const AnytimeOutput* anytime = nullptr) {
    const bool solved = r.status == pddl::SearchStatus::Solved;
    core::Json o;
    o["status"] = pddl::toString(r.status);
    core::Json& plan = o["plan"] = core::Json::array();
    for (const auto& step : steps)
        plan.push_back(step.toString());
    o["cost"] = solved ? core::Json(r.cost) : core::Json();
    o["unit_cost"] = task.unitCost;
    o["proved_optimal"] = solved && r.provedOptimal;
    o["plan_length"] = steps.size();
    if (report) {
        o["validated"] = report->valid;
        o["validation"] = report->summary();
    }
    o["planner"] = pddl::toString(s.search.planner);
    o["heuristic"] = pddl::toString(s.search.heuristic);
    o["optimal_requested"] = s.search.optimal;
    o["engine"] = r.stats.engine;
    o["grounding"] = {{"actions", task.stats.actions},
                      {"facts", task.stats.facts},
                      {"seconds", task.stats.seconds}};
    o["search"] = {{"seconds", r.stats.seconds},
                   {"expanded", r.stats.expanded},
                   {"evaluated", r.stats.evaluated},
                   {"generated", r.stats.generated},
                   {"memory_bytes", r.stats.memoryBytes}};
    if (s.out) o["out"] = *s.out;
    if (anytime) o["anytime"] = anytimeJson(r, *anytime);
    return core::dumpJson(o) + "\n";
}

/// The search result's steps as plan steps, checked by the validator on the lifted domain.
/// On failure prints the error and returns the exit code.
std::optional<int> resolveSteps(const pddl::GroundTask& task, const pddl::SearchResult& r,
                                std::vector<pddl::PlanStep>& steps) {
    steps.clear();
    steps.reserve(r.plan.size());
    for (std::size_t i = 0; i < r.plan.size(); ++i) {
        const pddl::ActionId id = r.plan[i];
        if (id < 0 || static_cast<std::size_t>(id) >= task.actions.size() || i >= r.steps.size())
            return reportError("plan", core::internalError("the search returned action index " +
                                                           std::to_string(id) +
                                                           ", outside the ground task"));
        auto step = pddl::parseStep(r.steps[i]);
        if (!step) {
            core::Error e = step.error();
            e.code = core::ErrorCode::Internal;
            e.within("reading ground action " + r.steps[i]);
            return reportError("plan", e);
        }
        steps.push_back(std::move(*step));
    }
    return std::nullopt;
}

pddl::SearchOptions withAnytimeOutput(const PlanSettings& s, const Inputs& inputs,
                                      const pddl::GroundTask& task, AnytimeOutput& output) {
    pddl::SearchOptions options = s.search;
    options.onPlan = [&s, &inputs, &task, &output](const pddl::SearchResult& r) {
        if (output.failure) return;
        std::vector<pddl::PlanStep> steps;
        if ((output.failure = resolveSteps(task, r, steps))) return;
        const pddl::ValidationReport report =
            pddl::validatePlan(inputs.domain, inputs.problem, steps);
        if (!report.valid) {
            std::fprintf(stderr,
                         "tamp plan: internal error: an improved plan fails validation on the "
                         "lifted domain: %s\n",
                         report.summary().c_str());
            output.failure = kExitInternal;
            return;
        }
        const std::size_t k = output.files.size() + 1;
        const std::string text = pddl::writePlan(steps, r.cost, task.unitCost);
        if (s.out) {
            output.files.push_back(*s.out + "." + std::to_string(k));
            if (auto w = core::writeFileAtomic(output.files.back(), text); !w) {
                output.failure = reportError("plan", w.error());
                return;
            }
        } else {
            output.files.emplace_back();
        }
        if (s.json) return;
        std::printf("; plan %zu: cost %lld, %zu steps, after %.3f s\n", k,
                    static_cast<long long>(r.cost), steps.size(),
                    r.improvements.empty() ? 0.0 : r.improvements.back().seconds);
        if (s.out)
            std::printf("; plan %zu written to %s\n", k, output.files.back().c_str());
        else
            std::fputs(text.c_str(), stdout);
        std::fflush(stdout);
    };
    return options;
}

int runPlan(const ParsedArgs& args) {
    auto settings = readSettings(args);
    if (!settings) {
        printBadInputJson(args.has("json"), "invalid options (see the message on stderr)");
        return kExitBadInput;
    }
    const PlanSettings& s = *settings;
    // --timeout counts from here: reading and parsing the files are part of it.
    const core::Deadline deadline(s.search.timeoutSeconds, interruptToken());
    int code = kExitOk;
    auto inputs = loadInputs("plan", args.positional[0], args.positional[1], code, s.json);
    if (!inputs) return code;

    pddl::GroundOptions groundOptions;
    groundOptions.compileFreeParameters = true;           // steps come from r.steps, resolved
    groundOptions.memoryLimitMB = s.search.memoryLimitMB; // --memory covers grounding too
    auto task = pddl::ground(inputs->domain, inputs->problem, deadline, groundOptions);
    if (!task) {
        const core::Error& e = task.error();
        if (e.code == core::ErrorCode::Unsolvable) {
            std::fprintf(stderr,
                         "tamp plan: unsolvable: the goal is unreachable even ignoring delete "
                         "effects (relaxed reachability): %s\n",
                         e.format().c_str());
            if (s.json)
                std::printf("%s\n", core::dumpJson({{"status", "unsolvable"},
                                                    {"plan", core::Json::array()},
                                                    {"cost", nullptr},
                                                    {"reason", e.message}})
                                        .c_str());
            return kExitUnsolvable;
        }
        printErrorJson(s.json, e);
        return reportError("plan", e);
    }

    AnytimeOutput anytime;
    pddl::SearchOptions options =
        s.search.anytime ? withAnytimeOutput(s, *inputs, *task, anytime) : s.search;
    if (options.timeoutSeconds > 0) {
        // Parsing and grounding count against the same budget.
        options.timeoutSeconds = std::max(1e-3, options.timeoutSeconds - deadline.elapsed());
    }
    const pddl::SearchResult r = pddl::search(*task, options);
    if (anytime.failure) return *anytime.failure;

    std::vector<pddl::PlanStep> steps;
    std::optional<pddl::ValidationReport> report;
    if (r.status == pddl::SearchStatus::Solved) {
        if (auto failed = resolveSteps(*task, r, steps)) return *failed;
        report = pddl::validatePlan(inputs->domain, inputs->problem, steps);
        if (!report->valid) {
            if (s.json) std::fputs(planJson(s, *task, r, steps, report).c_str(), stdout);
            std::fprintf(stderr,
                         "tamp plan: internal error: the planner's plan fails validation on the "
                         "lifted domain: %s\n",
                         report->summary().c_str());
            return kExitInternal;
        }
    }

    std::string planText;
    if (r.status == pddl::SearchStatus::Solved) {
        planText = pddl::writePlan(steps, r.cost, task->unitCost);
        if (s.out)
            if (auto w = core::writeFileAtomic(*s.out, planText); !w) {
                printErrorJson(s.json, w.error());
                return reportError("plan", w.error());
            }
    }

    if (s.json) {
        std::fputs(
            planJson(s, *task, r, steps, report, s.search.anytime ? &anytime : nullptr).c_str(),
            stdout);
    } else {
        if (r.status == pddl::SearchStatus::Solved) {
            if (s.search.anytime)
                std::printf("; best: plan %zu of %zu%s\n", r.improvements.size(),
                            r.improvements.size(),
                            r.provedOptimal ? " (no cheaper plan exists)" : "");
            if (s.out)
                std::printf("; plan written to %s\n", s.out->c_str());
            else if (!s.search.anytime)
                std::fputs(planText.c_str(), stdout);
            std::printf("; validated: %s\n", report->summary().c_str());
        }
        std::fputs(statsComments(s, *task, r).c_str(), stdout);
    }
    std::fflush(stdout);
    if (r.status != pddl::SearchStatus::Solved)
        std::fprintf(stderr, "tamp plan: %s: %s\n", pddl::toString(r.status),
                     statusSentence(r, options).c_str());
    return exitFor(r.status);
}

int runValidate(const ParsedArgs& args) {
    const bool json = args.has("json");
    int code = kExitOk;
    auto inputs = loadInputs("validate", args.positional[0], args.positional[1], code, json);
    if (!inputs) return code;
    const std::string& planPath = args.positional[2];
    auto plan = pddl::readPlanFile(planPath);
    if (!plan) {
        printErrorJson(json, plan.error());
        return reportError("validate", plan.error());
    }

    const pddl::ValidationReport report =
        pddl::validatePlan(inputs->domain, inputs->problem, *plan);
    int line = 0;
    if (report.failedStep >= 0 && static_cast<std::size_t>(report.failedStep) < plan->size())
        line = (*plan)[static_cast<std::size_t>(report.failedStep)].line;

    if (json) {
        core::Json o{{"valid", report.valid},
                     {"steps", plan->size()},
                     {"steps_applied", report.stepsApplied},
                     {"cost", report.cost},
                     {"unit_cost", report.unitCost},
                     {"goal_satisfied", report.goalSatisfied}};
        if (!report.valid) {
            o["failed_step"] =
                report.failedStep >= 0 ? core::Json(report.failedStep + 1) : core::Json();
            o["failed_action"] = report.failedAction;
            o["line"] = line > 0 ? core::Json(line) : core::Json();
            o["reason"] = report.reason;
        }
        o["summary"] = report.summary();
        std::printf("%s\n", core::dumpJson(o).c_str());
    }
    if (report.valid) {
        if (!json)
            std::printf("plan valid: %zu steps, cost %lld\n", plan->size(),
                        static_cast<long long>(report.cost));
        return kExitOk;
    }
    if (report.failedStep >= 0) {
        const std::string where = line > 0 ? planPath + ":" + std::to_string(line) : planPath;
        std::fprintf(stderr, "%s: error: step %d %s: %s\n", where.c_str(), report.failedStep + 1,
                     report.failedAction.c_str(), report.reason.c_str());
    } else {
        std::fprintf(stderr, "%s: error: plan invalid after all %zu steps: %s\n", planPath.c_str(),
                     report.stepsApplied, report.reason.c_str());
    }
    return kExitBadInput;
}

} // namespace

CommandSpec planCommand() {
    CommandSpec spec;
    spec.name = "plan";
    spec.summary = "solve a PDDL problem with the FF-style or optimal planner";
    spec.usage = "tamp plan DOMAIN PROBLEM [options]";
    spec.description =
        "Parses and grounds the domain and problem, searches for a plan, checks it with the "
        "independent validator on the lifted domain, and prints it in IPC format followed by "
        "'; cost = N' and statistics as ';' comment lines. Planners: ff (enforced "
        "hill-climbing, then LAMA-style lazy search with h_FF and landmarks), lama (that lazy "
        "search alone), astar (optimal with the "
        "chosen heuristic), auto (ff, and with --optimal A* bounded by the ff plan's cost). "
        "Exit status 2 when the goal is unreachable, 3 at the time or memory limit.";
    spec.minPositional = 2;
    spec.maxPositional = 2;
    spec.options = {
        {"planner", "ff|astar|auto|lama", "search (default ff; auto with --optimal)"},
        {"heuristic", "lmcut|hmax|blind", "A* heuristic (default lmcut)"},
        {"optimal", "", "prove the plan cost-optimal (A* after FF with --planner auto)"},
        {"timeout", "S", "time limit in seconds for grounding and search (default: none)"},
        {"memory", "MB", "memory limit of the search's state storage (default: none)"},
        {"out", "FILE", "write the plan to FILE (atomically) instead of standard output"},
        {"anytime", "",
         "after the first plan, search for cheaper ones until --timeout (default 10 s): "
         "each is printed, or written to FILE.1, FILE.2, ... with --out; FILE gets the best"},
        {"json", "", "print one JSON object: status, plan, cost and statistics"},
    };
    spec.run = runPlan;
    return spec;
}

CommandSpec validateCommand() {
    CommandSpec spec;
    spec.name = "validate";
    spec.summary = "check a plan against a PDDL domain and problem";
    spec.usage = "tamp validate DOMAIN PROBLEM PLAN [--json]";
    spec.description =
        "Simulates the plan (IPC format: one '(action arg ...)' per line, ';' comments) on the "
        "lifted domain and problem and checks the goal at the end. Prints 'plan valid: N "
        "steps, cost C', or 'PLAN:line: error: step k (action ...): reason' and exits with 1.";
    spec.minPositional = 3;
    spec.maxPositional = 3;
    spec.options = {
        {"json", "", "print one JSON object with the validation result"},
    };
    spec.run = runValidate;
    return spec;
}

} // namespace ts::cli
