// SPDX-License-Identifier: Apache-2.0
#include "bench_startup.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/text_file.h"
#include "engine_exec.h"

extern char** environ;

namespace ts::cli {
namespace {

namespace fs = std::filesystem;

// Two rooms and one ball: a plan of three steps.
constexpr const char* kTinyDomain = R"((define (domain tiny-gripper)
  (:requirements :strips)
  (:predicates (room ?r) (ball ?b) (at-robby ?r) (at ?b ?r) (free) (carry ?b))
  (:action move :parameters (?from ?to)
    :precondition (and (room ?from) (room ?to) (at-robby ?from))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?b ?r)
    :precondition (and (ball ?b) (room ?r) (at ?b ?r) (at-robby ?r) (free))
    :effect (and (carry ?b) (not (at ?b ?r)) (not (free))))
  (:action drop :parameters (?b ?r)
    :precondition (and (ball ?b) (room ?r) (carry ?b) (at-robby ?r))
    :effect (and (at ?b ?r) (free) (not (carry ?b)))))
)";
constexpr const char* kTinyProblem = R"((define (problem tiny-1) (:domain tiny-gripper)
  (:objects a b ball1)
  (:init (room a) (room b) (ball ball1) (at-robby a) (at ball1 a) (free))
  (:goal (at ball1 b)))
)";
constexpr const char* kTinyPlan = "(pick ball1 a)\n(move a b)\n(drop ball1 b)\n";

struct Sample {
    double ms = 0;
    double cpuMs = 0;
    double rssMB = 0;
    bool ok = false;
};

Sample spawnOnce(const std::string& exe, const std::vector<std::string>& args) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
    Sample s;
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int err = posix_spawn(&pid, exe.c_str(), &files, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&files);
    if (err != 0) return s;
    int status = 0;
    rusage usage{};
    if (::wait4(pid, &status, 0, &usage) != pid) return s;
    s.ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    s.rssMB = double(usage.ru_maxrss) / 1024.0; // kilobytes on Linux
    auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; };
    s.cpuMs = ms(usage.ru_utime) + ms(usage.ru_stime);
    s.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    return s;
}

double medianOf(std::vector<double> v) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

std::vector<StartupCase> measureStartup(int runs) {
    std::vector<StartupCase> out;
    if (runs <= 0) return out;
    std::error_code ec;
    const fs::path dir = fs::temp_directory_path(ec) /
                         ("tamp-startup-" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(dir, ec);
    const std::string domain = (dir / "domain.pddl").string(),
                      problem = (dir / "problem.pddl").string(), plan = (dir / "plan.txt").string();
    if (!core::writeFileAtomic(domain, kTinyDomain) ||
        !core::writeFileAtomic(problem, kTinyProblem) || !core::writeFileAtomic(plan, kTinyPlan))
        return out;
    const std::string light = frontEndPath(), engine = enginePath();
    struct Case {
        std::string name, exe;
        std::vector<std::string> args;
    };
    std::vector<Case> cases;
    if (!light.empty()) {
        cases.push_back({"tamp --version", light, {"--version"}});
        cases.push_back({"tamp --help", light, {"--help"}});
        cases.push_back({"tamp plan", light, {"plan", domain, problem}});
        cases.push_back({"tamp validate", light, {"validate", domain, problem, plan}});
    }
    if (!engine.empty()) {
        // What every command cost before the split: the full executable.
        cases.push_back({"tamp-engine --version", engine, {"--version"}});
        cases.push_back({"tamp-engine plan", engine, {"plan", domain, problem}});
    }
    for (const auto& c : cases) {
        StartupCase r;
        r.name = c.name;
        r.exe = c.exe;
        std::vector<double> ms, cpu, rss;
        for (int i = 0; i < runs; ++i) {
            const Sample s = spawnOnce(c.exe, c.args);
            if (!s.ok) continue;
            ms.push_back(s.ms);
            cpu.push_back(s.cpuMs);
            rss.push_back(s.rssMB);
        }
        r.runs = int(ms.size());
        if (!ms.empty()) {
            r.medianMs = medianOf(ms);
            r.maxMs = *std::max_element(ms.begin(), ms.end());
            r.medianCpuMs = medianOf(cpu);
            r.medianRssMB = medianOf(rss);
            r.maxRssMB = *std::max_element(rss.begin(), rss.end());
        }
        out.push_back(r);
    }
    fs::remove_all(dir, ec);
    return out;
}

core::Json startupJson(const std::vector<StartupCase>& cases) {
    core::Json list = core::Json::array();
    for (const auto& c : cases)
        list.push_back({{"case", c.name},
                        {"runs", c.runs},
                        {"median_ms", c.medianMs},
                        {"max_ms", c.maxMs},
                        {"median_cpu_ms", c.medianCpuMs},
                        {"median_rss_mb", c.medianRssMB},
                        {"max_rss_mb", c.maxRssMB}});
    return list;
}

} // namespace ts::cli
