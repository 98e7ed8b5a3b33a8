// SPDX-License-Identifier: Apache-2.0
#include "cli.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <sstream>

#include "core/parse.h"
#include "core/version.h"

namespace ts::cli {
namespace {

core::CancelSource& interruptSource() {
    static core::CancelSource source;
    return source;
}

extern "C" void onSignal(int) {
    // Only an atomic store: async-signal-safe.
    interruptSource().cancel();
}

const char* kExitCodeHelp =
    "Exit codes:\n"
    "  0   success\n"
    "  1   bad input (the message names the file, line and what was expected)\n"
    "  2   the problem was proved unsolvable / the goal is unreachable\n"
    "  3   time or memory limit reached\n"
    "  4   cancelled (SIGINT or SIGTERM)\n"
    "  70  internal error (a bug: please report it)\n";

std::string topHelp() {
    std::ostringstream out;
    out << "Usage: tamp COMMAND [ARGS] [OPTIONS]\n\n"
        << "Task-and-motion planning for the TIAGo mobile manipulator, headless.\n\n"
        << "Commands:\n";
    for (const auto& c : commands()) {
        out << "  " << c.name << std::string(c.name.size() < 13 ? 13 - c.name.size() : 1, ' ')
            << c.summary << '\n';
    }
    out << "\nOptions:\n  --help       show this help (or `tamp COMMAND --help`)\n"
        << "  --version    print the version\n\n"
        << kExitCodeHelp;
    return out.str();
}

} // namespace

int exitCodeFor(core::ErrorCode code) {
    switch (code) {
    case core::ErrorCode::BadInput:
    case core::ErrorCode::NotFound:
    case core::ErrorCode::Io: return kExitBadInput;
    case core::ErrorCode::Unsolvable: return kExitUnsolvable;
    case core::ErrorCode::Limit: return kExitLimit;
    case core::ErrorCode::Cancelled: return kExitCancelled;
    case core::ErrorCode::Internal: return kExitInternal;
    }
    return kExitInternal;
}

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
    auto it = options.find(name);
    if (it == options.end() || it->second.empty()) return std::nullopt;
    return it->second.back();
}

std::string ParsedArgs::valueOr(const std::string& name, const std::string& fallback) const {
    return value(name).value_or(fallback);
}

std::vector<std::string> ParsedArgs::values(const std::string& name) const {
    auto it = options.find(name);
    return it == options.end() ? std::vector<std::string>{} : it->second;
}

std::optional<double> ParsedArgs::number(const std::string& name, double fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    auto d = core::parseFiniteNumber(*v, "--" + name);
    if (d) return *d;
    std::fprintf(stderr, "tamp: %s\n", d.error().message.c_str());
    return std::nullopt;
}

std::optional<double> ParsedArgs::seconds(const std::string& name, double fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    auto d = core::parseSeconds(*v, "--" + name);
    if (d) return *d;
    std::fprintf(stderr, "tamp: %s\n", d.error().message.c_str());
    return std::nullopt;
}

std::optional<long long> ParsedArgs::integer(const std::string& name, long long fallback) const {
    auto v = value(name);
    if (!v) return fallback;
    try {
        std::size_t used = 0;
        long long n = std::stoll(*v, &used);
        if (used == v->size()) return n;
    } catch (const std::exception&) {
    }
    std::fprintf(stderr, "tamp: --%s expects an integer, got '%s'\n", name.c_str(), v->c_str());
    return std::nullopt;
}

std::string commandHelp(const CommandSpec& spec) {
    std::ostringstream out;
    out << "Usage: " << spec.usage << "\n\n" << spec.summary << "\n";
    if (!spec.description.empty()) out << '\n' << spec.description << '\n';
    if (!spec.options.empty()) {
        out << "\nOptions:\n";
        for (const auto& o : spec.options) {
            std::string left = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
            out << left << std::string(left.size() < 24 ? 24 - left.size() : 1, ' ') << o.help
                << (o.repeatable ? " (repeatable)" : "") << '\n';
        }
    }
    out << "  --help" << std::string(18, ' ') << "show this help\n\n" << kExitCodeHelp;
    return out.str();
}

std::optional<ParsedArgs> parseArgs(const CommandSpec& spec, const std::vector<std::string>& args) {
    ParsedArgs parsed;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() > 2 && a.starts_with("--")) {
            std::string name = a.substr(2);
            std::optional<std::string> inlineValue;
            if (auto eq = name.find('='); eq != std::string::npos) {
                inlineValue = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            const OptionSpec* opt = nullptr;
            for (const auto& o : spec.options)
                if (o.name == name) opt = &o;
            if (!opt) {
                std::fprintf(stderr, "tamp %s: unknown option '--%s' (see 'tamp %s --help')\n",
                             spec.name.c_str(), name.c_str(), spec.name.c_str());
                return std::nullopt;
            }
            if (!opt->repeatable && parsed.options.contains(name)) {
                std::fprintf(stderr, "tamp %s: option '--%s' given twice\n", spec.name.c_str(),
                             name.c_str());
                return std::nullopt;
            }
            auto& slot = parsed.options[name];
            if (opt->valueName.empty()) {
                if (inlineValue) {
                    std::fprintf(stderr, "tamp %s: option '--%s' takes no value\n",
                                 spec.name.c_str(), name.c_str());
                    return std::nullopt;
                }
                slot.emplace_back("1");
            } else if (inlineValue) {
                slot.push_back(*inlineValue);
            } else if (i + 1 < args.size()) {
                slot.push_back(args[++i]);
            } else {
                std::fprintf(stderr, "tamp %s: option '--%s' expects %s\n", spec.name.c_str(),
                             name.c_str(), opt->valueName.c_str());
                return std::nullopt;
            }
        } else {
            parsed.positional.push_back(a);
        }
    }
    const int n = static_cast<int>(parsed.positional.size());
    if (n < spec.minPositional || (spec.maxPositional >= 0 && n > spec.maxPositional)) {
        std::fprintf(stderr, "tamp %s: %s arguments; usage: %s\n", spec.name.c_str(),
                     n < spec.minPositional ? "missing" : "too many", spec.usage.c_str());
        return std::nullopt;
    }
    return parsed;
}

int reportError(const std::string& command, const core::Error& error) {
    std::fprintf(stderr, "tamp %s: %s\n", command.c_str(), error.format().c_str());
    return exitCodeFor(error.code);
}

core::CancelToken interruptToken() {
    return interruptSource().token();
}

namespace {

/// Buffered output fails late (a full disk, /dev/full, a closed pipe): flush, check the
/// stream's error flag, and turn a success into exit 1 when the output was lost.
int checkStandardOutput(int code) {
    const bool flushed = std::fflush(stdout) == 0;
    const int err = errno;
    if (flushed && !std::ferror(stdout)) return code;
    std::fprintf(stderr, "tamp: cannot write to standard output%s%s\n", flushed ? "" : ": ",
                 flushed ? "" : std::strerror(err));
    return code == kExitOk ? int(kExitBadInput) : code;
}

int runCommand(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::fputs(topHelp().c_str(), stderr);
        return kExitBadInput;
    }
    const std::string& first = args[0];
    if (first == "--help" || first == "-h" || first == "help") {
        std::fputs(topHelp().c_str(), stdout);
        return kExitOk;
    }
    if (first == "--version" || first == "-V") {
        std::printf("tamp %s\n", core::kVersion);
        return kExitOk;
    }
    for (const auto& spec : commands()) {
        if (spec.name != first) continue;
        std::vector<std::string> rest(args.begin() + 1, args.end());
        for (const auto& a : rest)
            if (a == "--help" || a == "-h") {
                // `tamp bench NAME --help` is answered by the bench command itself.
                if (spec.name == "bench" && !rest.empty() && rest[0] != a) break;
                std::fputs(commandHelp(spec).c_str(), stdout);
                return kExitOk;
            }
        if (spec.name == "bench") {
            // bench parses its own subcommand's options.
            ParsedArgs raw;
            raw.positional = rest;
            try {
                return spec.run(raw);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "tamp bench: internal error: %s\n", e.what());
                return kExitInternal;
            }
        }
        auto parsed = parseArgs(spec, rest);
        if (!parsed) return kExitBadInput;
        try {
            return spec.run(*parsed);
        } catch (const std::bad_alloc&) {
            std::fprintf(stderr, "tamp %s: out of memory\n", spec.name.c_str());
            return kExitLimit;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "tamp %s: internal error: %s\n", spec.name.c_str(), e.what());
            return kExitInternal;
        }
    }
    std::fprintf(stderr, "tamp: unknown command '%s' (see 'tamp --help')\n", first.c_str());
    return kExitBadInput;
}

} // namespace

void installInterruptHandlers() {
    (void)interruptSource(); // constructed here, never first inside the handler
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
}

int runCli(int argc, char** argv) {
    installInterruptHandlers();
    return checkStandardOutput(runCommand(argc, argv));
}

} // namespace ts::cli
