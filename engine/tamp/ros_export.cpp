// SPDX-License-Identifier: Apache-2.0
#include "tamp/ros_export.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <system_error>

#include <unistd.h>

#include "core/text_file.h"

namespace ts::tamp {

const char* toString(RosStepKind kind) {
    switch (kind) {
    case RosStepKind::Arm: return "arm";
    case RosStepKind::Gripper: return "gripper";
    case RosStepKind::Base: return "base";
    }
    return "?";
}

namespace {

namespace fs = std::filesystem;

constexpr double kSameTime = 1e-9; ///< s: two samples this close are one
constexpr double kStill = 1e-9;    ///< rad or m: a sample pair moving less stands still
constexpr double kLimitSlack = 1e-9;
/// A cubic from rest to rest (what a joint_trajectory_controller runs through two points
/// with zero velocities) peaks at 1.5 times its mean speed.
constexpr double kRestToRestPeak = 1.5;
constexpr const char* kFormat = "tamp-studio.ros-export";
constexpr const char* kPlanFile = "plan.yaml";

// --- YAML text ----------------------------------------------------------------------------

/// Shortest round-trip form with a '.' and a signed exponent, as PyYAML's float rule wants
/// ("1e-05" would be a string to it).
std::string num(double v) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, ec == std::errc() ? end : buf);
    if (s.find_first_of(".ni") != std::string::npos) return s; // has a dot, or inf/nan
    const auto e = s.find('e');
    if (e == std::string::npos) return s + ".0";
    return s.substr(0, e) + ".0" + s.substr(e);
}

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20 || c == 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", c);
            out += buf;
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

/// builtin_interfaces Time or Duration: whole seconds and nanoseconds in [0, 1e9).
std::string stamp(double t) {
    double sec = std::floor(t);
    long long nsec = std::llround((t - sec) * 1e9);
    if (nsec >= 1'000'000'000) {
        sec += 1;
        nsec -= 1'000'000'000;
    }
    return "{sec: " + std::to_string(static_cast<long long>(sec)) +
           ", nanosec: " + std::to_string(nsec) + "}";
}

std::string list(const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + num(v[i]);
    return s + "]";
}

std::string list(const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + quote(v[i]);
    return s + "]";
}

// --- the record's samples -----------------------------------------------------------------

struct Sample {
    double t = 0.0;
    std::vector<double> p;
};
using Segment = std::vector<Sample>;

struct JointInfo {
    std::string name;
    double lower = 0, upper = 0, velocity = 0; ///< velocity 0: the URDF gives none
    bool torso = false;
};

std::string at(double t) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.3f s", t);
    return buf;
}

/// How far apart two samples are; `planar`: (x, y, yaw) with yaw compared the short way.
double distance(const std::vector<double>& a, const std::vector<double>& b, bool planar) {
    double d = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j) {
        double dj = b[j] - a[j];
        if (planar && j == 2) dj = std::remainder(dj, 2 * M_PI);
        d = std::max(d, std::abs(dj));
    }
    return d;
}

/// The record's samples as moving segments: duplicates merged, still pairs (holds while
/// another part moves) between segments dropped. A jump or times that go back are refused.
core::Result<std::vector<Segment>> segmentsOf(const std::vector<double>& times,
                                              const std::vector<std::vector<double>>& points,
                                              bool planar, const std::string& what) {
    std::vector<Sample> s;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const bool finite = std::isfinite(times[i]) && std::ranges::all_of(points[i], [](double v) {
                                return std::isfinite(v);
                            });
        if (!finite) return core::fail(core::badInput(what + ": a non-finite value"));
        if (!s.empty()) {
            const Sample& last = s.back();
            if (times[i] < last.t - kSameTime)
                return core::fail(core::badInput(what + ": time goes back from " + at(last.t) +
                                                 " to " + at(times[i])));
            if (times[i] - last.t <= kSameTime) {
                if (distance(last.p, points[i], planar) > kStill)
                    return core::fail(core::badInput(
                        what + ": jumps at " + at(times[i]) +
                        " (two different positions at one time; no controller can follow)"));
                continue;
            }
        }
        s.push_back({times[i], points[i]});
    }
    std::vector<Segment> out;
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        if (distance(s[k].p, s[k + 1].p, planar) <= kStill) continue;
        if (out.empty() || out.back().back().t != s[k].t) out.push_back({s[k]});
        out.back().push_back(s[k + 1]);
    }
    return out;
}

core::Result<std::vector<JointInfo>> jointsOf(const std::vector<std::string>& names,
                                              const robot::RobotModel& model,
                                              const std::string& what) {
    std::vector<JointInfo> out;
    const auto& torso = model.groups().torso;
    for (const auto& n : names) {
        if (std::ranges::count(names, n) > 1)
            return core::fail(core::badInput(what + ": joint '" + n + "' is named twice"));
        auto q = model.qIndex(n);
        if (!q) {
            core::Error e = q.error();
            e.code = core::ErrorCode::BadInput;
            e.within(what);
            return core::fail(std::move(e));
        }
        JointInfo j;
        j.name = n;
        j.lower = model.lowerLimits()[*q];
        j.upper = model.upperLimits()[*q];
        j.velocity = model.velocityLimits()[*q];
        j.torso = std::ranges::find(torso, *q) != torso.end();
        out.push_back(std::move(j));
    }
    return out;
}

core::Status checkPositions(const std::vector<double>& p, double t,
                            const std::vector<JointInfo>& joints, const std::string& what) {
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const JointInfo& ji = joints[j];
        if (p[j] < ji.lower - kLimitSlack || p[j] > ji.upper + kLimitSlack) {
            char buf[160];
            std::snprintf(buf, sizeof buf,
                          ": %s is %.6g at %s, outside the URDF's limits [%.6g, %.6g]",
                          ji.name.c_str(), p[j], at(t).c_str(), ji.lower, ji.upper);
            return core::fail(core::badInput(what + buf));
        }
    }
    return {};
}

/// Factor by which the segment's time axis must stretch for every joint to stay within its
/// velocity limit between samples (1 when it does); `worst` names the fastest joint.
double stretchFor(const Segment& seg, const std::vector<JointInfo>& joints, std::string& worst,
                  double& speed) {
    double s = 1.0;
    for (std::size_t k = 0; k + 1 < seg.size(); ++k) {
        const double dt = seg[k + 1].t - seg[k].t;
        for (std::size_t j = 0; j < joints.size(); ++j) {
            if (joints[j].velocity <= 0) continue;
            const double v = std::abs(seg[k + 1].p[j] - seg[k].p[j]) / dt;
            if (v / joints[j].velocity > s) {
                s = v / joints[j].velocity;
                worst = joints[j].name;
                speed = v;
            }
        }
    }
    return s;
}

std::string jointTrajectoryYaml(const std::string& comment, const std::vector<std::string>& names,
                                const std::vector<double>& times,
                                const std::vector<std::vector<double>>& positions,
                                const std::vector<std::vector<double>>& velocities) {
    std::string y = "# " + comment + "\n";
    y += "header:\n  stamp: {sec: 0, nanosec: 0}\n  frame_id: \"\"\n";
    y += "joint_names: " + list(names) + "\n";
    y += "points:\n";
    for (std::size_t i = 0; i < times.size(); ++i) {
        y += "  - positions: " + list(positions[i]) + "\n";
        y += "    velocities: " + list(velocities[i]) + "\n";
        y += "    time_from_start: " + stamp(times[i]) + "\n";
    }
    return y;
}

/// Central differences inside, zero at both ends (the step starts and ends at rest).
std::vector<std::vector<double>> velocitiesOf(const std::vector<double>& t,
                                              const std::vector<std::vector<double>>& p) {
    std::vector<std::vector<double>> v(p.size(), std::vector<double>(p.front().size(), 0.0));
    for (std::size_t i = 1; i + 1 < p.size(); ++i)
        for (std::size_t j = 0; j < p[i].size(); ++j)
            v[i][j] = (p[i + 1][j] - p[i - 1][j]) / (t[i + 1] - t[i - 1]);
    return v;
}

std::string actionName(const std::string& action) {
    std::string n;
    for (char c : action) {
        if (c == '(' && n.empty()) continue;
        if (c == ' ' || c == ')') break;
        const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
        n += ok ? c : (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : '_';
    }
    return n.empty() ? "action" : n.substr(0, 40);
}

struct Builder {
    const ExecutionRecord& record;
    const robot::RobotModel& model;
    const RosExportOptions& options;
    std::vector<RosStep> steps;
    std::optional<std::vector<double>> gripperNow; ///< last commanded opening

    std::string target(const std::string& controller) const {
        return "/" + controller + "/follow_joint_trajectory";
    }

    core::Status armSteps(const ActionTrajectory& a, int action, std::vector<double>& ends) {
        const std::string what = "action " + std::to_string(action) + " " + a.action + ", arm";
        if (a.arm.empty() || a.arm.jointNames.empty()) return {};
        auto joints = jointsOf(a.arm.jointNames, model, "in " + what);
        if (!joints) return std::unexpected(joints.error());
        auto segs = segmentsOf(a.arm.times, a.arm.points, false, what);
        if (!segs) return std::unexpected(segs.error());
        for (std::size_t i = 0; i < a.arm.times.size(); ++i)
            if (auto st = checkPositions(a.arm.points[i], a.arm.times[i], *joints, what); !st)
                return st;
        for (const Segment& seg : *segs) {
            RosStep step;
            step.action = action;
            step.actionText = a.action;
            step.kind = RosStepKind::Arm;
            step.start = seg.front().t;
            step.end = seg.back().t;
            std::string worst;
            double speed = 0.0;
            const double s = stretchFor(seg, *joints, worst, speed);
            if (s > 1.0 + kLimitSlack) {
                char buf[200];
                std::snprintf(buf, sizeof buf,
                              "the record moves %s at %.4g, above its URDF velocity limit %.4g: "
                              "retimed %.3f times slower (%.3f s instead of %.3f s)",
                              worst.c_str(), speed, speed / s, s, s * (step.end - step.start),
                              step.end - step.start);
                step.notes.push_back(buf);
            }
            std::vector<double> times;
            std::vector<std::vector<double>> positions;
            for (const Sample& x : seg) {
                times.push_back(s > 1.0 + kLimitSlack ? (x.t - step.start) * s : x.t - step.start);
                positions.push_back(x.p);
            }
            step.duration = times.back();
            const auto velocities = velocitiesOf(times, positions);
            // One file per controller: TIAGo's torso and arm are separate controllers.
            for (bool torso : {false, true}) {
                std::vector<std::size_t> cols;
                for (std::size_t j = 0; j < joints->size(); ++j)
                    if ((*joints)[j].torso == torso) cols.push_back(j);
                if (cols.empty()) continue;
                auto pick = [&](const std::vector<std::vector<double>>& rows) {
                    std::vector<std::vector<double>> out;
                    for (const auto& r : rows) {
                        std::vector<double> v;
                        for (auto c : cols)
                            v.push_back(r[c]);
                        out.push_back(std::move(v));
                    }
                    return out;
                };
                std::vector<std::string> names;
                for (auto c : cols)
                    names.push_back((*joints)[c].name);
                const std::string& controller =
                    torso ? options.torsoController : options.armController;
                RosFile f;
                f.type = "trajectory_msgs/msg/JointTrajectory";
                f.target = target(controller);
                f.name = torso ? "torso" : "arm";
                f.points = int(times.size());
                f.text = jointTrajectoryYaml(controller + ": " + a.action, names, times,
                                             pick(positions), pick(velocities));
                step.files.push_back(std::move(f));
            }
            ends.push_back(step.end);
            steps.push_back(std::move(step));
        }
        return {};
    }

    core::Status baseSteps(const ActionTrajectory& a, int action, std::vector<double>& ends) {
        const std::string what = "action " + std::to_string(action) + " " + a.action + ", base";
        std::vector<std::vector<double>> points;
        for (const auto& p : a.base.poses)
            points.push_back({p.x, p.y, p.theta});
        auto segs = segmentsOf(a.base.times, points, true, what);
        if (!segs) return std::unexpected(segs.error());
        for (const Segment& seg : *segs) {
            RosStep step;
            step.action = action;
            step.actionText = a.action;
            step.kind = RosStepKind::Base;
            step.start = seg.front().t;
            step.end = seg.back().t;
            step.duration = step.end - step.start;
            const std::string frame = quote(options.frameId);
            std::string y = "# nav_msgs/Path: " + a.action + "\n";
            y += "header:\n  stamp: " + stamp(step.start) + "\n  frame_id: " + frame + "\n";
            y += "poses:\n";
            for (const Sample& x : seg) {
                y += "  - header: {stamp: " + stamp(x.t) + ", frame_id: " + frame + "}\n";
                y += "    pose:\n";
                y += "      position: {x: " + num(x.p[0]) + ", y: " + num(x.p[1]) + ", z: 0.0}\n";
                y += "      orientation: {x: 0.0, y: 0.0, z: " + num(std::sin(0.5 * x.p[2])) +
                     ", w: " + num(std::cos(0.5 * x.p[2])) + "}\n";
            }
            RosFile f;
            f.name = "base";
            f.type = "nav_msgs/msg/Path";
            f.target = options.followPathAction;
            f.points = int(seg.size());
            f.text = std::move(y);
            step.files.push_back(std::move(f));
            ends.push_back(step.end);
            steps.push_back(std::move(step));
        }
        return {};
    }

    core::Status gripperSteps(const ActionTrajectory& a, int action,
                              const std::vector<double>& ends) {
        const std::string what = "action " + std::to_string(action) + " " + a.action + ", gripper";
        if (a.gripper.empty() || a.gripper.jointNames.empty()) return {};
        auto joints = jointsOf(a.gripper.jointNames, model, "in " + what);
        if (!joints) return std::unexpected(joints.error());
        double previousKnot = a.startTime;
        for (std::size_t i = 0; i < a.gripper.times.size(); ++i) {
            const double g = a.gripper.times[i];
            const std::vector<double>& p = a.gripper.points[i];
            if (!std::isfinite(g) ||
                !std::ranges::all_of(p, [](double v) { return std::isfinite(v); }))
                return core::fail(core::badInput(what + ": a non-finite value"));
            if (auto st = checkPositions(p, g, *joints, what); !st) return st;
            const bool first = !gripperNow;
            if (!first && distance(*gripperNow, p, false) <= kStill) {
                previousKnot = g;
                continue;
            }
            // The fingers move after the motion before the knot has ended (the record's
            // pause before closing), not during it.
            double from = std::max(a.startTime, previousKnot);
            for (double e : ends)
                if (e <= g + kSameTime) from = std::max(from, e);
            from = std::min(from, g);
            RosStep step;
            step.action = action;
            step.actionText = a.action;
            step.kind = RosStepKind::Gripper;
            step.start = from;
            step.end = g;
            double need = 0.0;
            for (std::size_t j = 0; j < joints->size(); ++j) {
                const JointInfo& ji = (*joints)[j];
                if (ji.velocity <= 0) continue;
                const double travel =
                    first ? (std::isfinite(ji.upper - ji.lower) ? ji.upper - ji.lower : 0.0)
                          : std::abs(p[j] - (*gripperNow)[j]);
                need = std::max(need, kRestToRestPeak * travel / ji.velocity);
            }
            const double window = g - from;
            step.duration = std::max(window, need);
            char buf[240];
            if (first) {
                std::snprintf(buf, sizeof buf,
                              "the opening before the first gripper command is not in the "
                              "record: %.3f s allow the fingers' whole travel at their URDF "
                              "velocity limit",
                              step.duration);
                step.notes.push_back(buf);
            } else if (need > window + kSameTime) {
                std::snprintf(buf, sizeof buf,
                              "the record moves the fingers in %.3f s, faster than their URDF "
                              "velocity limit allows (a move from rest to rest needs %.3f s): "
                              "retimed to %.3f s",
                              window, need, step.duration);
                step.notes.push_back(buf);
            }
            std::vector<double> times;
            std::vector<std::vector<double>> positions;
            if (!first) {
                times.push_back(0.0);
                positions.push_back(*gripperNow);
            }
            times.push_back(step.duration);
            positions.push_back(p);
            const std::vector<std::vector<double>> still(positions.size(),
                                                         std::vector<double>(p.size(), 0.0));
            RosFile f;
            f.name = "gripper";
            f.type = "trajectory_msgs/msg/JointTrajectory";
            f.target = target(options.gripperController);
            f.points = int(times.size());
            f.text = jointTrajectoryYaml(options.gripperController + ": " + a.action,
                                         a.gripper.jointNames, times, positions, still);
            step.files.push_back(std::move(f));
            steps.push_back(std::move(step));
            gripperNow = p;
            previousKnot = g;
        }
        return {};
    }
};

std::string planYaml(const ExecutionRecord& record, const RosExportOptions& options,
                     const std::vector<RosStep>& steps) {
    std::string y = "# tamp-studio: an execution record as ROS 2 messages (docs/ros-replay.md).\n"
                    "# Run the steps in order, each after the one before has finished.\n";
    y += "format: " + quote(kFormat) + "\nversion: 1\n";
    y += "record: " + quote(options.recordName) + "\n";
    y += "world: " + quote(record.world) + "\n";
    y += "robot: " + quote(options.robotName) + "\n";
    y += "status: " + quote(toString(record.status)) + "\n";
    y += "frame_id: " + quote(options.frameId) + "\n";
    double total = 0.0;
    for (const auto& s : steps)
        total += s.duration;
    y += "duration: " + num(total) + "\n";
    y += "actions:\n";
    for (std::size_t k = 0; k < record.trajectories.size(); ++k) {
        const ActionTrajectory& a = record.trajectories[k];
        y += "  - index: " + std::to_string(k + 1) + "\n    action: " + quote(a.action) + "\n";
        y += "    start: " + num(a.startTime) + "\n    end: " + num(a.endTime) + "\n    steps: [";
        bool any = false;
        for (const auto& s : steps)
            if (s.action == int(k + 1)) {
                y += (any ? ", " : "") + std::to_string(s.index);
                any = true;
            }
        y += "]\n";
    }
    y += "steps:\n";
    for (const auto& s : steps) {
        y += "  - index: " + std::to_string(s.index) + "\n";
        y += "    action: " + quote(s.actionText) + "\n";
        y += "    action_index: " + std::to_string(s.action) + "\n";
        y += "    kind: " + std::string(toString(s.kind)) + "\n";
        y += "    start: " + num(s.start) + "\n    end: " + num(s.end) + "\n";
        y += "    duration: " + num(s.duration) + "\n";
        y += "    files:\n";
        for (const auto& f : s.files)
            y += "      - {file: " + quote(f.name) + ", type: " + quote(f.type) +
                 ", target: " + quote(f.target) + ", points: " + std::to_string(f.points) + "}\n";
        y += "    notes: " + list(s.notes) + "\n";
    }
    return y;
}

} // namespace

core::Result<RosExport> rosExport(const ExecutionRecord& record, const robot::RobotModel& model,
                                  const RosExportOptions& options) {
    if (record.trajectories.empty())
        return core::fail(core::badInput("the record has no executed action (status " +
                                         std::string(toString(record.status)) +
                                         "): nothing to export"));
    Builder b{record, model, options, {}, {}};
    for (std::size_t k = 0; k < record.trajectories.size(); ++k) {
        const ActionTrajectory& a = record.trajectories[k];
        const int action = int(k + 1);
        std::vector<double> ends;
        if (auto st = b.armSteps(a, action, ends); !st) return std::unexpected(st.error());
        if (auto st = b.baseSteps(a, action, ends); !st) return std::unexpected(st.error());
        if (auto st = b.gripperSteps(a, action, ends); !st) return std::unexpected(st.error());
    }
    // Time order; at one start the shorter step first (a gripper command before the motion
    // that starts when it ends).
    std::ranges::stable_sort(b.steps, [](const RosStep& x, const RosStep& y) {
        if (x.start != y.start) return x.start < y.start;
        return x.end < y.end;
    });
    RosExport out;
    double lastEnd = -1e300;
    int lastIndex = 0;
    for (std::size_t i = 0; i < b.steps.size(); ++i) {
        RosStep& s = b.steps[i];
        s.index = int(i + 1);
        if (s.start < lastEnd - 1e-6) {
            char buf[200];
            std::snprintf(buf, sizeof buf,
                          "in the record this %s motion starts at %.3f s, while step %d still "
                          "moves (until %.3f s): replayed after it",
                          toString(s.kind), s.start, lastIndex, lastEnd);
            s.notes.push_back(buf);
        }
        if (s.end >= lastEnd) {
            lastEnd = s.end;
            lastIndex = s.index;
        }
        char prefix[16];
        std::snprintf(prefix, sizeof prefix, "%03d", s.index);
        for (auto& f : s.files)
            f.name = std::string(prefix) + "-" + actionName(s.actionText) + "-" + f.name + ".yaml";
        for (const auto& n : s.notes)
            out.warnings.push_back("step " + std::to_string(s.index) + " (" + toString(s.kind) +
                                   " of " + s.actionText + "): " + n);
    }
    if (record.status != SolveStatus::Solved)
        out.warnings.push_back("the run ended '" + std::string(toString(record.status)) +
                               "': the " + std::to_string(record.trajectories.size()) +
                               " executed action(s) do not reach the goal");
    out.planYaml = planYaml(record, options, b.steps);
    out.steps = std::move(b.steps);
    return out;
}

namespace {

bool isExportFile(const std::string& name) {
    if (name == kPlanFile) return true;
    return name.size() > 9 && std::isdigit(static_cast<unsigned char>(name[0])) &&
           std::isdigit(static_cast<unsigned char>(name[1])) &&
           std::isdigit(static_cast<unsigned char>(name[2])) && name[3] == '-' &&
           name.ends_with(".yaml");
}

core::Error ioFail(const std::string& what, const std::error_code& ec) {
    return core::ioError(what + ": " + ec.message());
}

} // namespace

core::Status writeRosExport(const RosExport& out, const std::string& dirText) {
    if (dirText.empty()) return core::fail(core::badInput("no output folder given"));
    std::error_code ec;
    fs::path dir(dirText);
    const auto st = fs::status(dir, ec);
    const bool exists = fs::exists(st);
    if (exists) {
        if (!fs::is_directory(st))
            return core::fail(core::badInput(dirText + " exists and is not a folder"));
        dir = fs::canonical(dir, ec); // a symlink to a folder: replace the folder
        if (ec) return core::fail(ioFail("cannot resolve " + dirText, ec));
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
            const std::string name = it->path().filename().string();
            if (!isExportFile(name) || !it->is_regular_file())
                return core::fail(core::badInput(
                    dirText + " holds '" + name +
                    "', which is not from an earlier ROS export: choose an empty or new folder"));
        }
        if (ec) return core::fail(ioFail("cannot list " + dirText, ec));
    }
    dir = fs::absolute(dir, ec).lexically_normal();
    if (dir.filename().empty()) dir = dir.parent_path();
    const fs::path parent = dir.parent_path();
    fs::create_directories(parent, ec);
    if (ec) return core::fail(ioFail("cannot create folder " + parent.string(), ec));
    std::string tmpl = (parent / ("." + dir.filename().string() + ".tmp-XXXXXX")).string();
    if (::mkdtemp(tmpl.data()) == nullptr)
        return core::fail(core::ioError("cannot create a folder in " + parent.string() + ": " +
                                        std::error_code(errno, std::generic_category()).message()));
    const fs::path tmp(tmpl);
    auto cleanup = [&] {
        std::error_code ignored;
        fs::remove_all(tmp, ignored);
    };
    for (const auto& step : out.steps)
        for (const auto& f : step.files)
            if (auto s = core::writeFileAtomic((tmp / f.name).string(), f.text); !s) {
                cleanup();
                return s;
            }
    if (auto s = core::writeFileAtomic((tmp / kPlanFile).string(), out.planYaml); !s) {
        cleanup();
        return s;
    }
    fs::permissions(tmp,
                    fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                        fs::perms::others_read | fs::perms::others_exec,
                    ec);
    if (!exists) {
        fs::rename(tmp, dir, ec);
        if (ec) {
            cleanup();
            return core::fail(ioFail("cannot create " + dirText, ec));
        }
        return {};
    }
    // Swap: the earlier export moves aside, the new one takes its name, the old one goes.
    std::string oldTmpl = (parent / ("." + dir.filename().string() + ".old-XXXXXX")).string();
    if (::mkdtemp(oldTmpl.data()) == nullptr) {
        cleanup();
        return core::fail(core::ioError("cannot create a folder in " + parent.string()));
    }
    const fs::path old(oldTmpl);
    fs::rename(dir, old / "export", ec);
    if (ec) {
        cleanup();
        fs::remove(old, ec);
        return core::fail(ioFail("cannot replace " + dirText, ec));
    }
    fs::rename(tmp, dir, ec);
    if (ec) {
        const std::error_code why = ec;
        fs::rename(old / "export", dir, ec); // put the earlier export back
        cleanup();
        if (!ec) fs::remove(old, ec);
        return core::fail(ioFail("cannot replace " + dirText, why));
    }
    fs::remove_all(old, ec);
    return {};
}

} // namespace ts::tamp
