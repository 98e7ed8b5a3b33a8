// SPDX-License-Identifier: Apache-2.0
#include "cli.h"

#include <cerrno>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <memory>

#include <CLI/CLI.hpp>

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
    "  3   a limit was reached first: time, memory, or a sampling limit (gave up after\n"
    "      N iterations or base poses; nothing is proved, the message names the option)\n"
    "  4   cancelled (SIGINT or SIGTERM)\n"
    "  70  internal error (a bug: please report it)\n";

constexpr const char* kTopUsage = "tamp COMMAND [ARGS] [OPTIONS]";
constexpr const char* kTopSummary =
    "Task-and-motion planning for the TIAGo mobile manipulator, headless.";

/// CLI11's help in the project's layout: "Usage: ...", the summary and description, the
/// options with their value names, the commands, then the exit codes.
class HelpFormatter : public CLI::Formatter {
public:
    HelpFormatter(std::string usage, std::string intro)
        : usage_(std::move(usage)), intro_(std::move(intro)) {
        column_width(24);
    }
    std::string make_help(const CLI::App* app, std::string name,
                          CLI::AppFormatMode mode) const override {
        std::string text = CLI::Formatter::make_help(app, std::move(name), mode);
        // One blank line between sections, whatever CLI11 puts around its groups.
        for (std::size_t at; (at = text.find("\n\n\n")) != std::string::npos;)
            text.erase(at, 1);
        return text;
    }
    std::string make_usage(const CLI::App*, std::string) const override {
        return "Usage: " + usage_ + "\n\n" + intro_;
    }
    std::string make_description(const CLI::App*) const override { return {}; }
    std::string make_footer(const CLI::App*) const override { return kExitCodeHelp; }
    std::string make_option_opts(const CLI::Option* opt) const override {
        return opt->get_option_text().empty() ? "" : " " + opt->get_option_text();
    }

private:
    std::string usage_;
    std::string intro_;
};

std::shared_ptr<HelpFormatter> formatterFor(const CommandSpec& spec) {
    std::string intro = spec.summary + "\n";
    if (!spec.description.empty()) intro += "\n" + spec.description + "\n";
    return std::make_shared<HelpFormatter>(spec.usage, intro);
}

/// The command table as one CLI11 parser. Each command (and `bench NAME`) is a subcommand
/// whose options come from its OptionSpecs; values stay strings and the commands convert
/// them (ParsedArgs::number, integer, seconds), so messages name the option.
class Parser {
public:
    Parser() : top_(kTopSummary, "tamp") {
        top_.formatter(std::make_shared<HelpFormatter>(kTopUsage, std::string(kTopSummary) + "\n"));
        top_.set_help_flag("-h,--help", "show this help (or `tamp COMMAND --help`)");
        top_.set_version_flag("-V,--version", std::string("tamp ") + core::kVersion,
                              "print the version");
        top_.allow_extras();
        for (const auto& spec : commands())
            add(top_, spec, "Commands");
    }

    [[nodiscard]] std::string help() const { return top_.help(); }

    int run(const std::vector<std::string>& args) {
        std::vector<std::string> reversed(args.rbegin(), args.rend());
        try {
            top_.parse(reversed);
        } catch (const CLI::CallForHelp&) {
            std::fputs(top_.help().c_str(), stdout);
            return kExitOk;
        } catch (const CLI::CallForVersion& e) {
            std::printf("%s\n", e.what());
            return kExitOk;
        } catch (const CLI::ParseError& e) {
            return parseFailure(e);
        }
        Bound* b = selected();
        if (!b) {
            const auto extra = top_.remaining();
            std::fprintf(stderr, "tamp: unknown command '%s' (see 'tamp --help')\n",
                         extra.empty() ? "" : extra.front().c_str());
            return kExitBadInput;
        }
        auto parsed = collect(*b);
        if (!parsed) return kExitBadInput;
        try {
            return b->spec->run(*parsed);
        } catch (const std::bad_alloc&) {
            std::fprintf(stderr, "tamp %s: out of memory\n", b->fullName.c_str());
            return kExitLimit;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "tamp %s: internal error: %s\n", b->fullName.c_str(), e.what());
            return kExitInternal;
        }
    }

private:
    struct Bound {
        const CommandSpec* spec = nullptr;
        CLI::App* app = nullptr;
        std::string fullName; ///< "plan", "bench pddl"
        std::vector<std::string> positional;
    };
    CLI::App top_;
    std::deque<Bound> bound_; // stable addresses: CLI11 writes the positionals into them

    void add(CLI::App& parent, const CommandSpec& spec, const std::string& group) {
        CLI::App* app = parent.add_subcommand(spec.name, spec.summary);
        app->group(group);
        app->formatter(formatterFor(spec));
        app->set_help_flag("-h,--help", "show this help");
        app->allow_extras();
        Bound& b = bound_.emplace_back();
        b.spec = &spec;
        b.app = app;
        b.fullName = (&parent == &top_ ? "" : parent.get_name() + " ") + spec.name;
        app->add_option("ARGS", b.positional)->group("");
        for (const auto& o : spec.options) {
            const std::string help = o.help + (o.repeatable ? " (repeatable)" : "");
            if (o.valueName.empty()) {
                app->add_flag("--" + o.name, help)->group("Options");
            } else {
                app->add_option("--" + o.name, help)
                    ->option_text(o.valueName)
                    ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
                    ->group("Options");
            }
        }
        for (const auto& sub : spec.subcommands)
            add(*app, sub, "Benchmarks");
    }

    /// The innermost selected command.
    Bound* selected() {
        Bound* found = nullptr;
        for (auto& b : bound_)
            if (b.app->parsed() && (!found || b.app->get_parent() == found->app)) found = &b;
        return found;
    }

    const OptionSpec* optionNamed(const Bound& b, const std::string& flag) const {
        for (const auto& o : b.spec->options)
            if ("--" + o.name == flag) return &o;
        return nullptr;
    }

    std::optional<ParsedArgs> collect(const Bound& b) const {
        const char* name = b.fullName.c_str();
        for (const CLI::App* app = b.app; app; app = app->get_parent()) {
            for (const auto& extra : app->remaining()) {
                if (extra == "--") continue; // CLI11 keeps the end-of-options mark here
                if (extra.starts_with("-")) {
                    std::fprintf(stderr, "tamp %s: unknown option '%s' (see 'tamp %s --help')\n",
                                 name, extra.c_str(), name);
                } else {
                    std::fprintf(stderr,
                                 "tamp %s: unexpected argument '%s' (see 'tamp %s --help')\n", name,
                                 extra.c_str(), name);
                }
                return std::nullopt;
            }
        }
        ParsedArgs parsed;
        parsed.positional = b.positional;
        for (const auto& o : b.spec->options) {
            const CLI::Option* opt = b.app->get_option("--" + o.name);
            if (opt->count() == 0) continue;
            if (!o.repeatable && opt->count() > 1) {
                std::fprintf(stderr, "tamp %s: option '--%s' given twice\n", name, o.name.c_str());
                return std::nullopt;
            }
            auto& slot = parsed.options[o.name];
            for (const auto& v : opt->results()) {
                if (o.valueName.empty() && !v.empty() && v != "true") {
                    std::fprintf(stderr, "tamp %s: option '--%s' takes no value\n", name,
                                 o.name.c_str());
                    return std::nullopt;
                }
                slot.push_back(o.valueName.empty() ? "1" : v);
            }
        }
        const int n = static_cast<int>(parsed.positional.size());
        const CommandSpec& spec = *b.spec;
        if (n < spec.minPositional || (spec.maxPositional >= 0 && n > spec.maxPositional)) {
            std::fprintf(stderr, "tamp %s: %s arguments; usage: %s\n", name,
                         n < spec.minPositional ? "missing" : "too many", spec.usage.c_str());
            return std::nullopt;
        }
        return parsed;
    }

    int parseFailure(const CLI::ParseError& e) {
        Bound* b = selected();
        const std::string command = b ? " " + b->fullName : "";
        if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && b) {
            // CLI11 names the option first: "--timeout: 1 required S missing".
            const std::string what = e.what();
            const std::string flag = what.substr(0, what.find(':'));
            if (const OptionSpec* o = optionNamed(*b, flag)) {
                if (o->valueName.empty())
                    std::fprintf(stderr, "tamp%s: option '%s' takes no value\n", command.c_str(),
                                 flag.c_str());
                else
                    std::fprintf(stderr, "tamp%s: option '%s' expects %s\n", command.c_str(),
                                 flag.c_str(), o->valueName.c_str());
                return kExitBadInput;
            }
        }
        std::fprintf(stderr, "tamp%s: %s\n", command.c_str(), e.what());
        return kExitBadInput;
    }
};

std::string topHelp() {
    Parser parser;
    return parser.help();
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
    long long n = 0;
    const char* end = v->data() + v->size();
    auto [ptr, ec] = std::from_chars(v->data(), end, n);
    if (!v->empty() && ec == std::errc() && ptr == end) return n;
    std::fprintf(stderr, "tamp: --%s expects an integer, got '%s'\n", name.c_str(), v->c_str());
    return std::nullopt;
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
    if (args[0] == "help") args[0] = "--help";
    Parser parser;
    return parser.run(args);
}

} // namespace

void installInterruptHandlers() {
    (void)interruptSource(); // constructed here, never first inside the handler
    struct sigaction action {};
    action.sa_handler = onSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, nullptr);
    ::sigaction(SIGTERM, &action, nullptr);
    if (std::getenv(kInterruptsBlockedEnv) != nullptr) {
        // Blocked by the front end across exec: a signal that came meanwhile is delivered
        // now, to the handler, as a cancel.
        ::unsetenv(kInterruptsBlockedEnv);
        sigset_t interrupts;
        sigemptyset(&interrupts);
        sigaddset(&interrupts, SIGINT);
        sigaddset(&interrupts, SIGTERM);
        ::sigprocmask(SIG_UNBLOCK, &interrupts, nullptr);
    }
}

int runCli(int argc, char** argv) {
    installInterruptHandlers();
    return checkStandardOutput(runCommand(argc, argv));
}

} // namespace ts::cli
