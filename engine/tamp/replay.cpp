// SPDX-License-Identifier: Apache-2.0
#include "tamp/replay.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "tamp/symbolic_state.h"
#include "world/pddl_names.h"
#include "world/support.h"

namespace ts::tamp {
namespace {

/// Linear interpolation of samples at t, clamped to the first and last sample.
template <typename Get> auto sampleAt(const std::vector<double>& times, double t, Get get) {
    if (t <= times.front()) return get(0, 0, 0.0);
    if (t >= times.back()) return get(times.size() - 1, times.size() - 1, 0.0);
    const std::size_t j =
        std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const double span = times[j] - times[j - 1];
    return get(j - 1, j, span > 0.0 ? (t - times[j - 1]) / span : 1.0);
}

BasePose baseAt(const BaseTrajectory& base, double t) {
    return sampleAt(base.times, t, [&](std::size_t i, std::size_t j, double u) {
        const BasePose& p = base.poses[i];
        const BasePose& r = base.poses[j];
        const double dth = std::remainder(r.theta - p.theta, 2.0 * std::numbers::pi);
        return BasePose{p.x + u * (r.x - p.x), p.y + u * (r.y - p.y), p.theta + u * dth};
    });
}

} // namespace

double recordEnd(const ExecutionRecord& record) {
    double end = 0.0;
    for (const auto& a : record.trajectories)
        end = std::max(end, a.endTime);
    return end;
}

std::vector<Eigen::Vector3d> recordBasePath(const ExecutionRecord& record) {
    std::vector<Eigen::Vector3d> path;
    for (const auto& a : record.trajectories)
        for (const auto& p : a.base.poses)
            if (path.empty() || (Eigen::Vector2d(p.x, p.y) - path.back().head<2>()).norm() > 1e-6)
                path.emplace_back(p.x, p.y, p.theta);
    return path;
}

std::map<std::string, world::EntityId> recordNames(const world::Scene& scene) {
    // The record's symbols, derived as the geometric backend derived them (world::PddlNames).
    const world::PddlNames symbols(scene);
    std::map<std::string, world::EntityId> out(symbols.bySymbol().begin(),
                                               symbols.bySymbol().end());
    // Entity names second: a PDDL name another entity has keeps meaning that entity.
    scene.forEach([&](const world::Entity& e) { out.emplace(e.name, e.id); });
    return out;
}

Replay::Replay(std::shared_ptr<const ExecutionRecord> record, world::Scene start,
               const world::RobotStart& robot, robot::RobotModelPtr model)
    : record_(std::move(record)), start_(std::move(start)), model_(std::move(model)),
      names_(recordNames(start_)) {
    const BasePose& b = record_->initialBase;
    q0_ = model_ ? robot::startConfiguration(*model_, b.x, b.y, b.theta, robot.armPose)
                 : Eigen::VectorXd(Eigen::Vector3d(b.x, b.y, b.theta));

    std::vector<const AttachmentEvent*> events;
    for (const auto& a : record_->trajectories)
        for (const auto& ev : a.attachments)
            events.push_back(&ev);
    std::ranges::stable_sort(events, {}, [](const AttachmentEvent* e) { return e->time; });
    // Walk the events over a working copy of the scene: a grasp's offset is taken from where
    // the item is at that moment, a release's surface from what is under it then.
    world::Scene scene = start_;
    for (const AttachmentEvent* ev : events) {
        const auto item = entityOf(ev->item);
        if (!item) {
            ++unknownItems_;
            continue;
        }
        Step step;
        step.time = ev->time;
        step.item = *item;
        const auto support = entityOf(ev->parent);
        step.toGripper = !support;
        if (step.toGripper) {
            step.grasp_T_item =
                graspPose(configurationAt(ev->time)).inverse() * scene.globalPose(*item).isometry();
        } else {
            step.support = *support;
            step.rest =
                geometry::Pose::fromXyzYaw(ev->position.x, ev->position.y, ev->position.z, ev->yaw);
            (void)scene.setGlobalPose(*item, step.rest);
            if (auto under = world::surfaceUnder(scene, *item, {0.02, -1.0});
                under && under->owner == *support)
                step.surface = under->surface;
        }
        apply(step, scene);
        steps_.push_back(std::move(step));
    }
}

std::vector<double> Replay::actionStarts() const {
    std::vector<double> out;
    for (const auto& a : record_->trajectories)
        out.push_back(a.startTime);
    return out;
}

std::optional<world::EntityId> Replay::entityOf(const std::string& name) const {
    const auto it = names_.find(name);
    if (it == names_.end()) return std::nullopt;
    return it->second;
}

Eigen::Isometry3d Replay::graspPose(const Eigen::VectorXd& q) const {
    if (!model_ || model_->graspFrame() < 0 || q.size() != model_->nq())
        return Eigen::Isometry3d::Identity();
    robot::KinematicsData kin(*model_);
    robot::forwardKinematics(*model_, kin, q, model_->graspFrame());
    return kin.world_T_frame[std::size_t(model_->graspFrame())];
}

Eigen::VectorXd Replay::configurationAt(double t, int* action) const {
    Eigen::VectorXd q = q0_;
    if (action) *action = -1;
    for (std::size_t k = 0; k < record_->trajectories.size(); ++k) {
        const ActionTrajectory& a = record_->trajectories[k];
        if (a.startTime > t) break;
        if (action) *action = int(k);
        if (!a.base.empty() && a.base.poses.size() == a.base.times.size()) {
            const BasePose b = baseAt(a.base, t);
            q[0] = b.x, q[1] = b.y, q[2] = b.theta;
        }
        if (!model_ || q.size() != model_->nq()) continue;
        for (const JointTrajectory* traj : {&a.arm, &a.gripper}) {
            if (traj->empty() || traj->points.size() != traj->times.size()) continue;
            for (std::size_t c = 0; c < traj->jointNames.size(); ++c) {
                const auto qi = model_->qIndex(traj->jointNames[c]);
                if (!qi) continue;
                q[*qi] = sampleAt(traj->times, t, [&](std::size_t i, std::size_t j, double u) {
                    const auto& p = traj->points[i];
                    const auto& r = traj->points[j];
                    if (c >= p.size() || c >= r.size()) return q[*qi];
                    return p[c] + u * (r[c] - p[c]);
                });
            }
        }
    }
    return q;
}

void Replay::apply(const Step& step, world::Scene& scene) {
    if (step.toGripper) {
        (void)scene.reparent(step.item, world::kWorld);
        return;
    }
    (void)scene.setGlobalPose(step.item, step.rest);
    if (!scene.reparent(step.item, step.support, step.surface))
        (void)scene.reparent(step.item, step.support);
}

ReplayState Replay::at(double t) const {
    ReplayState out;
    out.scene = start_;
    out.q = configurationAt(t, &out.action);
    std::map<world::EntityId, const Step*> held;
    for (const Step& step : steps_) {
        if (step.time > t) break;
        apply(step, out.scene);
        if (step.toGripper)
            held[step.item] = &step;
        else
            held.erase(step.item);
        if (std::ranges::find(out.moved, step.item) == out.moved.end())
            out.moved.push_back(step.item);
    }
    if (!held.empty() && model_) {
        const Eigen::Isometry3d world_T_grasp = graspPose(out.q);
        for (const auto& [item, step] : held)
            (void)out.scene.setGlobalPose(item, geometry::Pose(world_T_grasp * step->grasp_T_item));
    }
    for (const auto& [item, step] : held)
        out.held.push_back(item);

    // Facts learned in an iteration are known once its last motion has ended.
    std::map<int, double> iterationEnd;
    for (const auto& a : record_->trajectories)
        iterationEnd[a.iteration] = std::max(iterationEnd[a.iteration], a.endTime);
    double known = 0.0;
    std::set<std::pair<world::EntityId, world::EntityId>> blocks;
    for (const auto& it : record_->iterations) {
        if (auto e = iterationEnd.find(it.index); e != iterationEnd.end())
            known = std::max(known, e->second);
        if (known > t) break;
        for (const auto& fact : it.learned) {
            if (fact == "(cleared all block facts)") {
                blocks.clear();
                continue;
            }
            const auto atom = parseAtom(fact);
            if (!atom || atom->predicate != "block" || atom->args.size() < 2) continue;
            const auto blocker = entityOf(atom->args[0]), blocked = entityOf(atom->args[1]);
            if (!blocker || !blocked) continue;
            if (atom->positive)
                blocks.insert({*blocker, *blocked});
            else
                blocks.erase({*blocker, *blocked});
        }
    }
    out.blocks.assign(blocks.begin(), blocks.end());
    out.unknownItems = unknownItems_;
    return out;
}

ReplayState replayAt(const ExecutionRecord& record, const world::Scene& scene,
                     const world::RobotStart& robot, const robot::RobotModel* model, double t) {
    // Non-owning shared pointers: the replay lives only for this call.
    const std::shared_ptr<const ExecutionRecord> r(std::shared_ptr<void>{}, &record);
    const robot::RobotModelPtr m(std::shared_ptr<void>{}, model);
    return Replay(r, scene, robot, m).at(t);
}

} // namespace ts::tamp
