// SPDX-License-Identifier: Apache-2.0
// `tamp bench ik`: IK success and speed (issue 5 benchmarks) and the cost of whole-robot FK.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "cli.h"
#include "core/rng.h"
#include "ik/ik_solver.h"
#include "robot/robot_model.h"
#include "robot/tiago.h"

namespace ts::cli {

namespace {

// Per-thread CPU time: the figures stay meaningful on a loaded machine (wall time is also
// what the IK's budget uses, so a loaded machine can only lower the success rate).
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Timing {
    std::vector<double> seconds;
    int successes = 0;
    int total = 0;
    double attempts = 0;
    double iterations = 0;
    [[nodiscard]] double mean() const {
        double s = 0;
        for (double x : seconds)
            s += x;
        return seconds.empty() ? 0 : s / double(seconds.size());
    }
    [[nodiscard]] double percentile(double p) const {
        if (seconds.empty()) return 0;
        std::vector<double> v = seconds;
        std::sort(v.begin(), v.end());
        const std::size_t i = std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5));
        return v[i];
    }
    [[nodiscard]] double rate() const { return total ? double(successes) / total : 0; }
};

Eigen::VectorXd randomArmTorso(const robot::RobotModel& model, const Eigen::VectorXd& base,
                               core::Rng& rng) {
    Eigen::VectorXd q = base;
    for (int i : robot::tiago::kArmTorsoIndices)
        q[i] = rng.uniform(model.lowerLimits()[i], model.upperLimits()[i]);
    return q;
}

Timing benchArmTorso(const robot::RobotModelPtr& model, int count, std::uint64_t seed) {
    ik::IkOptions options;
    options.mode = ik::IkMode::ArmTorso;
    options.timeBudget = 0.005;
    ik::IkSolver solver(model, options);
    core::Rng targets(seed), restarts = core::Rng(seed).fork("ik");
    robot::KinematicsData kin(*model);
    const Eigen::VectorXd home = *model->namedConfiguration("home");
    Timing t;
    for (int k = 0; k < count; ++k) {
        const Eigen::VectorXd goal = randomArmTorso(*model, home, targets);
        robot::forwardKinematics(*model, kin, goal);
        ik::IkRequest request;
        request.world_T_target = kin.world_T_frame[std::size_t(model->graspFrame())];
        request.seed = home;
        const double start = cpuSeconds();
        const ik::IkResult r = solver.solve(request, restarts);
        t.seconds.push_back(cpuSeconds() - start);
        ++t.total;
        t.attempts += r.attempts;
        t.iterations += r.iterations;
        if (r.ok())
            ++t.successes;
        else if (std::getenv("TS_BENCH_VERBOSE"))
            std::fprintf(stderr, "fail %d: %s attempts %d iterations %d\n", k, r.describe().c_str(),
                         r.attempts, r.iterations);
    }
    return t;
}

double benchFk(const robot::RobotModelPtr& model, std::uint64_t seed) {
    core::Rng rng(seed);
    robot::KinematicsData kin(*model);
    std::vector<Eigen::VectorXd> qs;
    const Eigen::VectorXd home = *model->namedConfiguration("home");
    for (int i = 0; i < 256; ++i)
        qs.push_back(randomArmTorso(*model, home, rng));
    const int reps = 200000;
    double sink = 0;
    const double start = cpuSeconds();
    for (int i = 0; i < reps; ++i) {
        robot::forwardKinematics(*model, kin, qs[std::size_t(i & 255)]);
        sink += kin.world_T_frame.back().translation().x();
    }
    const double s = cpuSeconds() - start;
    if (sink == 12345.678) std::printf(" ");
    return s / reps;
}

} // namespace

CommandSpec benchIkCommand() {
    CommandSpec spec;
    spec.name = "ik";
    spec.summary = "inverse kinematics success and speed";
    spec.usage = "tamp bench ik [--targets N] [--seed S] [--json]";
    spec.description =
        "Arm+torso IK on N random reachable targets (FK of random configurations, seed 'home', "
        "5 ms budget, 1e-5 m / 1e-4 rad), and the time of whole-robot forward kinematics.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"},
                    {"targets", "N", "number of arm+torso targets (default 10000)"},
                    {"seed", "S", "random seed (default 1)"}};
    spec.run = [](const ParsedArgs& args) {
        const auto targets = args.integer("targets", 10000);
        const auto seed = args.integer("seed", 1);
        if (!targets || !seed) return int(kExitBadInput);
        if (*targets < 1) {
            std::fprintf(stderr, "tamp bench ik: --targets must be positive\n");
            return int(kExitBadInput);
        }
        auto model = robot::tiago::loadTiago();
        if (!model) return reportError("bench ik", model.error());
        const double fk = benchFk(*model, std::uint64_t(*seed));
        const Timing arm = benchArmTorso(*model, int(*targets), std::uint64_t(*seed));
        if (args.has("json")) {
            std::printf("{\"fk_us\": %.4f, \"arm_torso\": {\"targets\": %d, \"success\": %.5f, "
                        "\"mean_ms\": %.4f, \"median_ms\": %.4f, \"p95_ms\": %.4f, "
                        "\"max_ms\": %.4f}}\n",
                        fk * 1e6, arm.total, arm.rate(), arm.mean() * 1e3,
                        arm.percentile(0.5) * 1e3, arm.percentile(0.95) * 1e3,
                        arm.percentile(1.0) * 1e3);
        } else {
            std::printf("forward kinematics, whole robot : %.3f us\n", fk * 1e6);
            std::printf("arm+torso IK, %d targets        : success %.3f %%, mean %.3f ms, "
                        "median %.3f ms, p95 %.3f ms, max %.3f ms\n",
                        arm.total, 100 * arm.rate(), arm.mean() * 1e3, arm.percentile(0.5) * 1e3,
                        arm.percentile(0.95) * 1e3, arm.percentile(1.0) * 1e3);
            std::printf("  mean restarts %.2f, mean solver iterations %.1f\n",
                        arm.attempts / arm.total, arm.iterations / arm.total);
        }
        return int(kExitOk);
    };
    return spec;
}

} // namespace ts::cli
