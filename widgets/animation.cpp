// SPDX-License-Identifier: Apache-2.0
#include "animation.h"

#include <algorithm>

#include "tamp/symbolic_state.h"
#include "world/pddl_names.h"
#include "world_draw.h"

namespace ts::widgets {

namespace {

/// Linear interpolation of a sampled signal at t (clamped to its ends).
template <typename Times, typename Get> auto sample(const Times& times, double t, Get get) {
    if (t <= times.front()) return get(0, 0, 0.0);
    if (t >= times.back()) return get(times.size() - 1, times.size() - 1, 0.0);
    const auto it = std::upper_bound(times.begin(), times.end(), t);
    const std::size_t i = std::size_t(it - times.begin());
    const double span = times[i] - times[i - 1];
    return get(i - 1, i, span > 0 ? (t - times[i - 1]) / span : 1.0);
}

geometry::Pose planar(double x, double y, double z, double yaw) {
    return geometry::Pose::fromXyzYaw(x, y, z, yaw);
}

} // namespace

void Animation::setRecord(std::shared_ptr<const tamp::ExecutionRecord> record,
                          const world::Scene& scene, const world::RobotStart& start,
                          RobotDrawer* robot) {
    record_ = std::move(record);
    robot_ = robot;
    byName_.clear();
    start_.clear();
    centreOffset_.clear();
    // The record names entities by their PDDL symbols, derived as the backend derived them.
    const world::PddlNames symbols(scene);
    for (const auto& [symbol, id] : symbols.bySymbol())
        byName_[symbol] = toId(id);
    scene.forEach([&](const world::Entity& e) {
        const Id id = toId(e.id);
        const geometry::Pose p = scene.globalPose(e.id);
        start_[id] = p;
        const geometry::Aabb b = scene.worldAabb(e.id);
        centreOffset_[id] =
            b.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(p.position - b.centre());
    });
    world::RobotStart s = start;
    if (record_) {
        s.x = record_->initialBase.x;
        s.y = record_->initialBase.y;
        s.yaw = record_->initialBase.theta;
    }
    if (robot_)
        q0_ = robot_->startConfiguration(s);
    else
        q0_ = Eigen::Vector3d(s.x, s.y, s.yaw);
}

Id Animation::entityOf(const std::string& name) const {
    const auto it = byName_.find(name);
    return it == byName_.end() ? 0 : it->second;
}

double Animation::duration() const {
    if (!record_ || record_->trajectories.empty()) return 0.0;
    double end = 0.0;
    for (const auto& a : record_->trajectories)
        end = std::max(end, a.endTime);
    return end;
}

std::vector<double> Animation::actionStarts() const {
    std::vector<double> out;
    if (record_)
        for (const auto& a : record_->trajectories)
            out.push_back(a.startTime);
    return out;
}

Eigen::VectorXd Animation::configurationAt(double t, int* action) const {
    Eigen::VectorXd q = q0_;
    *action = -1;
    if (!record_) return q;
    const bool full = robot_ && robot_->loaded() && q.size() == robot_->nq();
    for (std::size_t k = 0; k < record_->trajectories.size(); ++k) {
        const auto& a = record_->trajectories[k];
        if (a.startTime > t) break;
        *action = int(k);
        if (!a.base.empty()) {
            const tamp::BasePose b =
                sample(a.base.times, t, [&](std::size_t i, std::size_t j, double u) {
                    const auto& p = a.base.poses[i];
                    const auto& r = a.base.poses[j];
                    const double dth = std::remainder(r.theta - p.theta, 2 * M_PI);
                    return tamp::BasePose{p.x + u * (r.x - p.x), p.y + u * (r.y - p.y),
                                          p.theta + u * dth};
                });
            q[0] = b.x, q[1] = b.y, q[2] = b.theta;
        }
        for (const auto* traj : {&a.arm, &a.gripper}) {
            if (traj->empty() || !full) continue;
            const std::vector<double> v =
                sample(traj->times, t, [&](std::size_t i, std::size_t j, double u) {
                    std::vector<double> out(traj->points[i].size());
                    for (std::size_t c = 0; c < out.size() && c < traj->points[j].size(); ++c)
                        out[c] = traj->points[i][c] + u * (traj->points[j][c] - traj->points[i][c]);
                    return out;
                });
            for (std::size_t c = 0; c < traj->jointNames.size() && c < v.size(); ++c) {
                const int qi = robot_->qIndex(traj->jointNames[c]);
                if (qi >= 0) q[qi] = v[c];
            }
        }
    }
    return q;
}

Animation::Frame Animation::at(double t) const {
    Frame f;
    f.q = configurationAt(t, &f.action);
    if (!record_) return f;
    // Attachment events in time order decide where each item is.
    std::vector<const tamp::AttachmentEvent*> events;
    for (const auto& a : record_->trajectories)
        for (const auto& ev : a.attachments)
            events.push_back(&ev);
    std::ranges::stable_sort(events, {}, [](const tamp::AttachmentEvent* e) { return e->time; });
    std::map<Id, Eigen::Isometry3d> held; // item → grasp_T_item
    for (const auto* ev : events) {
        if (ev->time > t) break;
        const Id id = entityOf(ev->item);
        if (id == 0) continue;
        const bool toGripper = entityOf(ev->parent) == 0; // the arm is no entity
        if (toGripper) {
            int unused = 0;
            const Eigen::VectorXd qa = configurationAt(ev->time, &unused);
            const geometry::Pose now = f.items.contains(id) ? f.items[id] : start_.at(id);
            const Eigen::Isometry3d grasp =
                robot_ ? robot_->graspPose(qa) : Eigen::Isometry3d::Identity();
            held[id] = grasp.inverse() * now.isometry();
        } else {
            held.erase(id);
            const Eigen::Vector3d offset =
                centreOffset_.contains(id) ? centreOffset_.at(id) : Eigen::Vector3d::Zero();
            const geometry::Pose startPose = start_.at(id);
            // Keep the item's tilt from the start; the event gives its centre and yaw.
            geometry::Pose p = planar(ev->position.x, ev->position.y, ev->position.z, ev->yaw);
            const geometry::Pose yawOnly = planar(0, 0, 0, startPose.yaw());
            p.orientation =
                (p.orientation * yawOnly.orientation.conjugate() * startPose.orientation)
                    .normalized();
            p.position += offset;
            f.items[id] = p;
        }
    }
    if (!held.empty() && robot_) {
        const Eigen::Isometry3d grasp = robot_->graspPose(f.q);
        for (const auto& [id, g_T_i] : held)
            f.items[id] = geometry::Pose(grasp * g_T_i);
    }
    return f;
}

std::map<Id, Id> Animation::finalSupports() const {
    std::map<Id, Id> out;
    if (!record_) return out;
    for (const auto& a : record_->trajectories)
        for (const auto& ev : a.attachments) {
            const Id item = entityOf(ev.item), parent = entityOf(ev.parent);
            if (item == 0) continue;
            if (parent == 0)
                out.erase(item);
            else
                out[item] = parent;
        }
    return out;
}

} // namespace ts::widgets
