// SPDX-License-Identifier: Apache-2.0
#include "tamp/execution_record.h"

#include <cmath>

#include "core/text_file.h"

namespace ts::tamp {

const char* toString(SolveStatus status) {
    switch (status) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::Unsolvable: return "unsolvable";
    case SolveStatus::Timeout: return "timeout";
    case SolveStatus::Cancelled: return "cancelled";
    case SolveStatus::Failed: return "failed";
    case SolveStatus::Stopped: return "stopped";
    case SolveStatus::GaveUp: return "gave-up";
    }
    return "?";
}

const char* toString(PlanStatus status) {
    switch (status) {
    case PlanStatus::Solved: return "solved";
    case PlanStatus::NoPlan: return "no plan";
    case PlanStatus::Timeout: return "timeout";
    case PlanStatus::Cancelled: return "cancelled";
    case PlanStatus::Failed: return "failed";
    }
    return "?";
}

namespace {

constexpr const char* kFormat = "tamp-studio.execution-record";

// Reading is lenient about types the way the format always was: a member that is absent or
// of another type reads as empty / zero; only the checks in fromJson() reject a record.
const Json& member(const Json& j, const char* key) {
    static const Json null;
    if (!j.is_object()) return null;
    auto it = j.find(key);
    return it == j.end() ? null : *it;
}
std::string str(const Json& j) {
    return j.is_string() ? j.get<std::string>() : std::string();
}
double number(const Json& j) {
    return j.is_number() ? j.get<double>() : 0.0;
}
bool flag(const Json& j) {
    return j.is_boolean() && j.get<bool>();
}
std::int64_t integer(const Json& j) {
    if (j.is_number_integer()) return j.get<std::int64_t>();
    if (j.is_number_float()) {
        const double d = j.get<double>();
        if (std::isfinite(d) && std::fabs(d) < 9.2e18) return static_cast<std::int64_t>(d);
    }
    return 0;
}
const Json& items(const Json& j) {
    static const Json empty = Json::array();
    return j.is_array() ? j : empty;
}

std::vector<std::string> strings(const Json& j) {
    std::vector<std::string> out;
    for (const auto& s : items(j))
        out.push_back(str(s));
    return out;
}
std::vector<double> numbers(const Json& j) {
    std::vector<double> out;
    for (const auto& d : items(j))
        out.push_back(number(d));
    return out;
}
Json vec3(const Vec3& v) {
    return Json::array({v.x, v.y, v.z});
}
Vec3 vec3(const Json& j) {
    if (!j.is_array() || j.size() != 3) return {};
    return {number(j[0]), number(j[1]), number(j[2])};
}
Json base(const BasePose& b) {
    return Json::array({b.x, b.y, b.theta});
}
BasePose base(const Json& j) {
    if (!j.is_array() || j.size() != 3) return {};
    return {number(j[0]), number(j[1]), number(j[2])};
}

PlanStatus planStatusFrom(const std::string& s) {
    for (auto st : {PlanStatus::Solved, PlanStatus::NoPlan, PlanStatus::Timeout,
                    PlanStatus::Cancelled, PlanStatus::Failed})
        if (s == toString(st)) return st;
    return PlanStatus::Failed;
}

Json joints(const JointTrajectory& t) {
    return Json{{"joints", t.jointNames}, {"times", t.times}, {"points", t.points}};
}
JointTrajectory joints(const Json& j) {
    JointTrajectory t;
    t.jointNames = strings(member(j, "joints"));
    t.times = numbers(member(j, "times"));
    for (const auto& p : items(member(j, "points")))
        t.points.push_back(numbers(p));
    return t;
}

} // namespace

Json ExecutionRecord::toJson() const {
    Json j;
    j["format"] = kFormat;
    j["version"] = 1;
    j["world"] = world;
    j["seed"] = seed;
    j["seedText"] = std::to_string(seed); // for readers that keep numbers as doubles
    j["optimal"] = optimal;
    j["goal"] = goal;
    j["status"] = toString(status);
    j["message"] = message;
    j["totals"] = Json{{"solver", totals.solver},
                       {"ik", totals.ik},
                       {"armPlanning", totals.armPlanning},
                       {"basePlanning", totals.basePlanning},
                       {"sampling", totals.sampling},
                       {"trajectoryDuration", totals.trajectoryDuration},
                       {"wall", totals.wall},
                       {"iterations", totals.iterations},
                       {"actions", totals.actions},
                       {"learnedFacts", totals.learnedFacts}};
    if (metrics) j["metrics"] = metrics->toJson();
    j["executedPlan"] = executedPlan;
    j["initialBase"] = base(initialBase);
    Json& itemsOut = j["initialItems"] = Json::array();
    for (const auto& i : initialItems)
        itemsOut.push_back(Json{{"item", i.item},
                                {"parent", i.parent},
                                {"position", vec3(i.position)},
                                {"yaw", i.yaw}});
    Json& its = j["iterations"] = Json::array();
    for (const auto& it : iterations)
        its.push_back(Json{{"index", it.index},
                           {"planStatus", toString(it.planStatus)},
                           {"solver", it.solver},
                           {"seconds", it.seconds},
                           {"evaluated", it.evaluated},
                           {"generated", it.generated},
                           {"groundActions", it.groundActions},
                           {"plan", it.plan},
                           {"executedActions", it.executedActions},
                           {"failedAction", it.failedAction},
                           {"failure", it.failure},
                           {"learned", it.learned},
                           {"sampled", it.sampled},
                           {"problem", it.problemText}});
    Json& trs = j["trajectories"] = Json::array();
    for (const auto& tr : trajectories) {
        Json poses = Json::array();
        for (const auto& p : tr.base.poses)
            poses.push_back(base(p));
        Json att = Json::array();
        for (const auto& a : tr.attachments)
            att.push_back(Json{{"time", a.time},
                               {"item", a.item},
                               {"parent", a.parent},
                               {"position", vec3(a.position)},
                               {"yaw", a.yaw}});
        trs.push_back(Json{{"action", tr.action},
                           {"iteration", tr.iteration},
                           {"start", tr.startTime},
                           {"end", tr.endTime},
                           {"base", Json{{"times", tr.base.times}, {"poses", std::move(poses)}}},
                           {"arm", joints(tr.arm)},
                           {"gripper", joints(tr.gripper)},
                           {"attachments", std::move(att)}});
    }
    j["domain"] = domainText;
    return j;
}

core::Result<ExecutionRecord> ExecutionRecord::fromJson(const Json& j) {
    if (str(member(j, "format")) != kFormat)
        return core::fail(core::badInput("not an execution record (format is not '" +
                                         std::string(kFormat) + "')"));
    if (integer(member(j, "version")) != 1)
        return core::fail(core::badInput("unsupported execution record version " +
                                         std::to_string(integer(member(j, "version")))));
    ExecutionRecord r;
    r.world = str(member(j, "world"));
    const Json& seed = member(j, "seed");
    r.seed = seed.is_number_unsigned() ? seed.get<std::uint64_t>()
                                       : static_cast<std::uint64_t>(integer(seed));
    if (auto s = str(member(j, "seedText")); !s.empty()) {
        try {
            r.seed = std::stoull(s);
        } catch (...) {
            return core::fail(core::badInput("execution record: malformed seedText '" + s + "'"));
        }
    }
    r.optimal = flag(member(j, "optimal"));
    r.goal = strings(member(j, "goal"));
    std::string st = str(member(j, "status"));
    r.status = SolveStatus::Failed;
    for (auto s :
         {SolveStatus::Solved, SolveStatus::Unsolvable, SolveStatus::Timeout,
          SolveStatus::Cancelled, SolveStatus::Failed, SolveStatus::Stopped, SolveStatus::GaveUp})
        if (st == toString(s)) r.status = s;
    r.message = str(member(j, "message"));
    const Json& t = member(j, "totals");
    r.totals.solver = number(member(t, "solver"));
    r.totals.ik = number(member(t, "ik"));
    r.totals.armPlanning = number(member(t, "armPlanning"));
    r.totals.basePlanning = number(member(t, "basePlanning"));
    r.totals.sampling = number(member(t, "sampling"));
    r.totals.trajectoryDuration = number(member(t, "trajectoryDuration"));
    r.totals.wall = number(member(t, "wall"));
    r.totals.iterations = static_cast<int>(integer(member(t, "iterations")));
    r.totals.actions = static_cast<int>(integer(member(t, "actions")));
    r.totals.learnedFacts = static_cast<int>(integer(member(t, "learnedFacts")));
    if (const Json& m = member(j, "metrics"); m.is_object())
        r.metrics = ExecutionMetrics::fromJson(m);
    r.executedPlan = strings(member(j, "executedPlan"));
    r.initialBase = base(member(j, "initialBase"));
    for (const auto& o : items(member(j, "initialItems")))
        r.initialItems.push_back(InitialItem{str(member(o, "item")), str(member(o, "parent")),
                                             vec3(member(o, "position")),
                                             number(member(o, "yaw"))});
    for (const auto& o : items(member(j, "iterations"))) {
        IterationRecord it;
        it.index = static_cast<int>(integer(member(o, "index")));
        it.planStatus = planStatusFrom(str(member(o, "planStatus")));
        it.solver = str(member(o, "solver"));
        it.seconds = number(member(o, "seconds"));
        it.evaluated = static_cast<std::uint64_t>(integer(member(o, "evaluated")));
        it.generated = static_cast<std::uint64_t>(integer(member(o, "generated")));
        it.groundActions = static_cast<std::size_t>(integer(member(o, "groundActions")));
        it.plan = strings(member(o, "plan"));
        it.executedActions = static_cast<int>(integer(member(o, "executedActions")));
        it.failedAction = str(member(o, "failedAction"));
        it.failure = str(member(o, "failure"));
        it.learned = strings(member(o, "learned"));
        it.sampled = strings(member(o, "sampled"));
        it.problemText = str(member(o, "problem"));
        r.iterations.push_back(std::move(it));
    }
    for (const auto& o : items(member(j, "trajectories"))) {
        ActionTrajectory tr;
        tr.action = str(member(o, "action"));
        tr.iteration = static_cast<int>(integer(member(o, "iteration")));
        tr.startTime = number(member(o, "start"));
        tr.endTime = number(member(o, "end"));
        const Json& b = member(o, "base");
        tr.base.times = numbers(member(b, "times"));
        for (const auto& p : items(member(b, "poses")))
            tr.base.poses.push_back(base(p));
        if (tr.base.poses.size() != tr.base.times.size())
            return core::fail(core::badInput("execution record: base trajectory of " + tr.action +
                                             " has mismatched sizes"));
        tr.arm = joints(member(o, "arm"));
        tr.gripper = joints(member(o, "gripper"));
        for (const auto* jt : {&tr.arm, &tr.gripper}) {
            if (jt->points.size() != jt->times.size())
                return core::fail(core::badInput("execution record: joint trajectory of " +
                                                 tr.action + " has mismatched sizes"));
            for (const auto& p : jt->points)
                if (p.size() != jt->jointNames.size())
                    return core::fail(core::badInput("execution record: joint trajectory of " +
                                                     tr.action + " has a point of wrong size"));
        }
        for (const auto& e : items(member(o, "attachments")))
            tr.attachments.push_back(AttachmentEvent{
                number(member(e, "time")), str(member(e, "item")), str(member(e, "parent")),
                vec3(member(e, "position")), number(member(e, "yaw"))});
        r.trajectories.push_back(std::move(tr));
    }
    r.domainText = str(member(j, "domain"));
    return r;
}

core::Status ExecutionRecord::write(const std::string& path) const {
    return core::writeFileAtomic(path, core::dumpJson(toJson(), 1) + "\n");
}

core::Result<ExecutionRecord> ExecutionRecord::read(const std::string& path) {
    auto text = core::readTextFile(path);
    if (!text) return std::unexpected(text.error());
    auto json = core::parseJson(*text, path);
    if (!json) return std::unexpected(json.error());
    auto r = fromJson(*json);
    if (!r) {
        auto e = r.error();
        e.within("in " + path);
        return core::fail(std::move(e));
    }
    return r;
}

} // namespace ts::tamp
