// SPDX-License-Identifier: Apache-2.0
#include "tamp/execution_record.h"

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

Json strings(const std::vector<std::string>& v) {
    Json a = Json::array();
    for (const auto& s : v)
        a.push(s);
    return a;
}
std::vector<std::string> strings(const Json& j) {
    std::vector<std::string> out;
    for (const auto& s : j.items())
        out.push_back(s.asString());
    return out;
}
Json numbers(const std::vector<double>& v) {
    Json a = Json::array();
    for (double d : v)
        a.push(d);
    return a;
}
std::vector<double> numbers(const Json& j) {
    std::vector<double> out;
    for (const auto& d : j.items())
        out.push_back(d.asNumber());
    return out;
}
Json vec3(const Vec3& v) {
    return Json(Json::Array{v.x, v.y, v.z});
}
Vec3 vec3(const Json& j) {
    const auto& a = j.items();
    if (a.size() != 3) return {};
    return {a[0].asNumber(), a[1].asNumber(), a[2].asNumber()};
}
Json base(const BasePose& b) {
    return Json(Json::Array{b.x, b.y, b.theta});
}
BasePose base(const Json& j) {
    const auto& a = j.items();
    if (a.size() != 3) return {};
    return {a[0].asNumber(), a[1].asNumber(), a[2].asNumber()};
}

PlanStatus planStatusFrom(const std::string& s) {
    for (auto st : {PlanStatus::Solved, PlanStatus::NoPlan, PlanStatus::Timeout,
                    PlanStatus::Cancelled, PlanStatus::Failed})
        if (s == toString(st)) return st;
    return PlanStatus::Failed;
}

Json joints(const JointTrajectory& t) {
    Json j;
    j.set("joints", strings(t.jointNames));
    j.set("times", numbers(t.times));
    Json pts = Json::array();
    for (const auto& p : t.points)
        pts.push(numbers(p));
    j.set("points", std::move(pts));
    return j;
}
JointTrajectory joints(const Json& j) {
    JointTrajectory t;
    t.jointNames = strings(j["joints"]);
    t.times = numbers(j["times"]);
    for (const auto& p : j["points"].items())
        t.points.push_back(numbers(p));
    return t;
}

} // namespace

Json ExecutionRecord::toJson() const {
    Json j;
    j.set("format", kFormat);
    j.set("version", 1);
    j.set("world", world);
    j.set("seed", static_cast<std::uint64_t>(seed));
    j.set("seedText", std::to_string(seed)); // exact even beyond 2^53
    j.set("optimal", optimal);
    j.set("goal", strings(goal));
    j.set("status", toString(status));
    j.set("message", message);
    Json t;
    t.set("solver", totals.solver);
    t.set("ik", totals.ik);
    t.set("armPlanning", totals.armPlanning);
    t.set("basePlanning", totals.basePlanning);
    t.set("sampling", totals.sampling);
    t.set("trajectoryDuration", totals.trajectoryDuration);
    t.set("wall", totals.wall);
    t.set("iterations", totals.iterations);
    t.set("actions", totals.actions);
    t.set("learnedFacts", totals.learnedFacts);
    j.set("totals", std::move(t));
    j.set("executedPlan", strings(executedPlan));
    j.set("initialBase", base(initialBase));
    Json items = Json::array();
    for (const auto& i : initialItems) {
        Json o;
        o.set("item", i.item);
        o.set("parent", i.parent);
        o.set("position", vec3(i.position));
        o.set("yaw", i.yaw);
        items.push(std::move(o));
    }
    j.set("initialItems", std::move(items));
    Json its = Json::array();
    for (const auto& it : iterations) {
        Json o;
        o.set("index", it.index);
        o.set("planStatus", toString(it.planStatus));
        o.set("solver", it.solver);
        o.set("seconds", it.seconds);
        o.set("evaluated", it.evaluated);
        o.set("generated", it.generated);
        o.set("groundActions", static_cast<std::uint64_t>(it.groundActions));
        o.set("plan", strings(it.plan));
        o.set("executedActions", it.executedActions);
        o.set("failedAction", it.failedAction);
        o.set("failure", it.failure);
        o.set("learned", strings(it.learned));
        o.set("sampled", strings(it.sampled));
        o.set("problem", it.problemText);
        its.push(std::move(o));
    }
    j.set("iterations", std::move(its));
    Json trs = Json::array();
    for (const auto& tr : trajectories) {
        Json o;
        o.set("action", tr.action);
        o.set("iteration", tr.iteration);
        o.set("start", tr.startTime);
        o.set("end", tr.endTime);
        Json b;
        b.set("times", numbers(tr.base.times));
        Json poses = Json::array();
        for (const auto& p : tr.base.poses)
            poses.push(base(p));
        b.set("poses", std::move(poses));
        o.set("base", std::move(b));
        o.set("arm", joints(tr.arm));
        o.set("gripper", joints(tr.gripper));
        Json att = Json::array();
        for (const auto& a : tr.attachments) {
            Json e;
            e.set("time", a.time);
            e.set("item", a.item);
            e.set("parent", a.parent);
            e.set("position", vec3(a.position));
            e.set("yaw", a.yaw);
            att.push(std::move(e));
        }
        o.set("attachments", std::move(att));
        trs.push(std::move(o));
    }
    j.set("trajectories", std::move(trs));
    j.set("domain", domainText);
    return j;
}

core::Result<ExecutionRecord> ExecutionRecord::fromJson(const Json& j) {
    if (j["format"].asString() != kFormat)
        return core::fail(core::badInput("not an execution record (format is not '" +
                                         std::string(kFormat) + "')"));
    if (j["version"].asInt() != 1)
        return core::fail(core::badInput("unsupported execution record version " +
                                         std::to_string(j["version"].asInt())));
    ExecutionRecord r;
    r.world = j["world"].asString();
    r.seed = static_cast<std::uint64_t>(j["seed"].asNumber());
    if (auto s = j["seedText"].asString(); !s.empty()) {
        try {
            r.seed = std::stoull(s);
        } catch (...) {
            return core::fail(core::badInput("execution record: malformed seedText '" + s + "'"));
        }
    }
    r.optimal = j["optimal"].asBool();
    r.goal = strings(j["goal"]);
    std::string st = j["status"].asString();
    r.status = SolveStatus::Failed;
    for (auto s : {SolveStatus::Solved, SolveStatus::Unsolvable, SolveStatus::Timeout,
                   SolveStatus::Cancelled, SolveStatus::Failed, SolveStatus::Stopped,
                   SolveStatus::GaveUp})
        if (st == toString(s)) r.status = s;
    r.message = j["message"].asString();
    const Json& t = j["totals"];
    r.totals.solver = t["solver"].asNumber();
    r.totals.ik = t["ik"].asNumber();
    r.totals.armPlanning = t["armPlanning"].asNumber();
    r.totals.basePlanning = t["basePlanning"].asNumber();
    r.totals.sampling = t["sampling"].asNumber();
    r.totals.trajectoryDuration = t["trajectoryDuration"].asNumber();
    r.totals.wall = t["wall"].asNumber();
    r.totals.iterations = static_cast<int>(t["iterations"].asInt());
    r.totals.actions = static_cast<int>(t["actions"].asInt());
    r.totals.learnedFacts = static_cast<int>(t["learnedFacts"].asInt());
    r.executedPlan = strings(j["executedPlan"]);
    r.initialBase = base(j["initialBase"]);
    for (const auto& o : j["initialItems"].items())
        r.initialItems.push_back(InitialItem{o["item"].asString(), o["parent"].asString(),
                                             vec3(o["position"]), o["yaw"].asNumber()});
    for (const auto& o : j["iterations"].items()) {
        IterationRecord it;
        it.index = static_cast<int>(o["index"].asInt());
        it.planStatus = planStatusFrom(o["planStatus"].asString());
        it.solver = o["solver"].asString();
        it.seconds = o["seconds"].asNumber();
        it.evaluated = static_cast<std::uint64_t>(o["evaluated"].asInt());
        it.generated = static_cast<std::uint64_t>(o["generated"].asInt());
        it.groundActions = static_cast<std::size_t>(o["groundActions"].asInt());
        it.plan = strings(o["plan"]);
        it.executedActions = static_cast<int>(o["executedActions"].asInt());
        it.failedAction = o["failedAction"].asString();
        it.failure = o["failure"].asString();
        it.learned = strings(o["learned"]);
        it.sampled = strings(o["sampled"]);
        it.problemText = o["problem"].asString();
        r.iterations.push_back(std::move(it));
    }
    for (const auto& o : j["trajectories"].items()) {
        ActionTrajectory tr;
        tr.action = o["action"].asString();
        tr.iteration = static_cast<int>(o["iteration"].asInt());
        tr.startTime = o["start"].asNumber();
        tr.endTime = o["end"].asNumber();
        tr.base.times = numbers(o["base"]["times"]);
        for (const auto& p : o["base"]["poses"].items())
            tr.base.poses.push_back(base(p));
        if (tr.base.poses.size() != tr.base.times.size())
            return core::fail(core::badInput("execution record: base trajectory of " + tr.action +
                                             " has mismatched sizes"));
        tr.arm = joints(o["arm"]);
        tr.gripper = joints(o["gripper"]);
        for (const auto* jt : {&tr.arm, &tr.gripper}) {
            if (jt->points.size() != jt->times.size())
                return core::fail(core::badInput("execution record: joint trajectory of " +
                                                 tr.action + " has mismatched sizes"));
            for (const auto& p : jt->points)
                if (p.size() != jt->jointNames.size())
                    return core::fail(core::badInput("execution record: joint trajectory of " +
                                                     tr.action + " has a point of wrong size"));
        }
        for (const auto& e : o["attachments"].items())
            tr.attachments.push_back(AttachmentEvent{e["time"].asNumber(), e["item"].asString(),
                                                     e["parent"].asString(), vec3(e["position"]),
                                                     e["yaw"].asNumber()});
        r.trajectories.push_back(std::move(tr));
    }
    r.domainText = j["domain"].asString();
    return r;
}

core::Status ExecutionRecord::write(const std::string& path) const {
    return core::writeFileAtomic(path, toJson().dump(1) + "\n");
}

core::Result<ExecutionRecord> ExecutionRecord::read(const std::string& path) {
    auto text = core::readTextFile(path);
    if (!text) return std::unexpected(text.error());
    auto json = Json::parse(*text, path);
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
