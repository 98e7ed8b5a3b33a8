// SPDX-License-Identifier: Apache-2.0
#include "robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace ts::robot {

using core::Result;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Edit distance for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min(
                {prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string suggestions(std::string_view name, const std::vector<std::string>& names) {
    std::vector<std::pair<std::size_t, std::string>> scored;
    for (const auto& n : names)
        scored.emplace_back(editDistance(name, n), n);
    std::sort(scored.begin(), scored.end());
    std::string out;
    for (std::size_t i = 0; i < scored.size() && i < 3; ++i) {
        out += (i ? ", '" : "'") + scored[i].second + "'";
    }
    return out;
}

} // namespace

JointGroupNames tiagoJointGroupNames() {
    JointGroupNames g;
    for (int k = 1; k <= 7; ++k)
        g.arm.push_back("arm_" + std::to_string(k) + "_joint");
    g.torso = {"torso_lift_joint"};
    g.gripper = {"gripper_right_finger_joint", "gripper_left_finger_joint", "gripper_finger_joint",
                 "hand_thumb_joint",           "hand_index_joint",          "hand_mrl_joint"};
    g.head = {"head_1_joint", "head_2_joint"};
    g.toolLink = "arm_tool_link";
    return g;
}

namespace {

// An orthonormal basis (u, v) of the plane normal to the unit vector n, with u x v = n.
std::pair<Eigen::Vector3d, Eigen::Vector3d> planeBasis(const Eigen::Vector3d& n) {
    const Eigen::Vector3d e =
        std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d u = (e - e.dot(n) * n).normalized();
    return {u, n.cross(u)};
}

} // namespace

Result<std::shared_ptr<const RobotModel>> RobotModel::build(const UrdfRobot& urdf,
                                                            const ModelOptions& options) {
    std::shared_ptr<RobotModel> m(new RobotModel());
    m->name_ = urdf.name;
    if (urdf.links.empty())
        return core::fail(core::badInput("robot '" + urdf.name + "' has no links"));

    std::map<std::string, int> urdfLink;
    for (std::size_t i = 0; i < urdf.links.size(); ++i)
        urdfLink[urdf.links[i].name] = int(i);
    std::map<std::string, int> urdfJoint;
    for (std::size_t j = 0; j < urdf.joints.size(); ++j)
        urdfJoint[urdf.joints[j].name] = int(j);
    std::map<std::string, std::vector<int>> childJoints; // parent link -> urdf joints
    std::set<std::string> isChild;
    for (std::size_t j = 0; j < urdf.joints.size(); ++j) {
        const auto& uj = urdf.joints[j];
        if (!urdfLink.contains(uj.parent) || !urdfLink.contains(uj.child))
            return core::fail(core::badInput("joint '" + uj.name + "' names an unknown link"));
        childJoints[uj.parent].push_back(int(j));
        isChild.insert(uj.child);
    }
    std::vector<std::string> roots;
    for (const auto& l : urdf.links)
        if (!isChild.contains(l.name)) roots.push_back(l.name);
    if (roots.size() != 1)
        return core::fail(core::badInput("robot '" + urdf.name +
                                         "' needs exactly one root link, has " +
                                         std::to_string(roots.size())));

    // Mimic joints follow a movable, non-mimic joint: resolve chains, refuse cycles.
    struct MimicOf {
        int master = -1;
        double multiplier = 1, offset = 0;
    };
    std::map<int, MimicOf> mimicOf;
    for (std::size_t j = 0; j < urdf.joints.size(); ++j) {
        if (!urdf.joints[j].mimic) continue;
        MimicOf r;
        int cur = int(j);
        std::set<int> seen;
        while (urdf.joints[std::size_t(cur)].mimic) {
            if (!seen.insert(cur).second)
                return core::fail(core::badInput("mimic joints form a cycle through joint '" +
                                                 urdf.joints[std::size_t(cur)].name + "'"));
            const Mimic& mm = *urdf.joints[std::size_t(cur)].mimic;
            auto it = urdfJoint.find(mm.joint);
            if (it == urdfJoint.end())
                return core::fail(core::badInput("joint '" + urdf.joints[std::size_t(cur)].name +
                                                 "' mimics unknown joint '" + mm.joint + "'"));
            // value(cur) = mm.multiplier * value(next) + mm.offset
            r.offset = r.multiplier * mm.offset + r.offset;
            r.multiplier *= mm.multiplier;
            cur = it->second;
        }
        const UrdfJoint& master = urdf.joints[std::size_t(cur)];
        if (master.type == JointType::Fixed || master.type == JointType::Planar)
            return core::fail(core::badInput("joint '" + urdf.joints[j].name + "' mimics '" +
                                             master.name + "', which is " + toString(master.type) +
                                             " (a mimic needs a one-DoF joint to follow)"));
        if (urdf.joints[j].type == JointType::Fixed || urdf.joints[j].type == JointType::Planar)
            return core::fail(core::badInput("joint '" + urdf.joints[j].name + "' is " +
                                             toString(urdf.joints[j].type) +
                                             " and cannot mimic another joint"));
        r.master = cur;
        mimicOf[int(j)] = r;
    }

    // Movable, non-mimic URDF joints in document order give the configuration layout.
    std::map<int, int> qOfUrdfJoint;
    int nq = options.planarBase ? 3 : 0;
    for (std::size_t j = 0; j < urdf.joints.size(); ++j) {
        if (urdf.joints[j].type == JointType::Fixed || mimicOf.contains(int(j))) continue;
        qOfUrdfJoint[int(j)] = nq;
        nq += urdf.joints[j].type == JointType::Planar ? 3 : 1;
    }
    m->nq_ = nq;
    m->qJoint_.assign(std::size_t(nq), -1);

    auto addLink = [&](std::string name, int parent, Joint joint, const UrdfLink* source) {
        Link link;
        link.name = std::move(name);
        link.parent = parent;
        if (source) {
            link.visuals = source->visuals;
            link.collisions = source->collisions;
        }
        const int index = int(m->links_.size());
        if (parent >= 0) {
            joint.parentLink = parent;
            joint.childLink = index;
            link.joint = int(m->joints_.size());
            if (joint.qIndex >= 0 && joint.mimicOf < 0)
                m->qJoint_[std::size_t(joint.qIndex)] = link.joint;
            m->joints_.push_back(std::move(joint));
        }
        m->links_.push_back(std::move(link));
        return index;
    };

    int parent = -1;
    if (options.planarBase) {
        parent = addLink("world", -1, {}, nullptr);
        Joint x;
        x.name = "base_x_joint";
        x.type = JointType::Prismatic;
        x.axis = Eigen::Vector3d::UnitX();
        x.qIndex = 0;
        x.lower = -kInf;
        x.upper = kInf;
        x.velocity = 1.0;
        x.isVirtual = true;
        parent = addLink("base_x_link", parent, x, nullptr);
        Joint y = x;
        y.name = "base_y_joint";
        y.axis = Eigen::Vector3d::UnitY();
        y.qIndex = 1;
        parent = addLink("base_y_link", parent, y, nullptr);
        Joint yaw = x;
        yaw.name = "base_yaw_joint";
        yaw.type = JointType::Continuous;
        yaw.axis = Eigen::Vector3d::UnitZ();
        yaw.qIndex = 2;
        yaw.velocity = 2.09;
        // The URDF root hangs on base_yaw_joint.
        const int rootUrdf = urdfLink[roots.front()];
        parent = addLink(roots.front(), parent, yaw, &urdf.links[std::size_t(rootUrdf)]);
    } else {
        parent = addLink(roots.front(), -1, {}, &urdf.links[std::size_t(urdfLink[roots.front()])]);
    }

    // Joint index in joints_ of each URDF joint (the theta joint for a planar one), for mimics.
    std::map<int, int> modelJointOf;
    std::vector<std::pair<int, int>> pendingMimics; // (model joint, urdf joint)

    // Depth-first, children in document order.
    std::vector<std::pair<std::string, int>> stack{{roots.front(), parent}};
    while (!stack.empty()) {
        auto [linkName, linkIndex] = stack.back();
        stack.pop_back();
        auto it = childJoints.find(linkName);
        if (it == childJoints.end()) continue;
        for (int uj : it->second) {
            const UrdfJoint& u = urdf.joints[std::size_t(uj)];
            const UrdfLink* source = &urdf.links[std::size_t(urdfLink[u.child])];
            if (u.type == JointType::Planar) {
                const int q0 = qOfUrdfJoint[uj];
                const auto [axisU, axisV] = planeBasis(u.axis);
                Joint x;
                x.name = u.name + "/x";
                x.type = JointType::Prismatic;
                x.parent_T_joint = u.parent_T_joint;
                x.axis = axisU;
                x.qIndex = q0;
                x.lower = -kInf;
                x.upper = kInf;
                x.velocity = u.velocity;
                x.isVirtual = true;
                const int lx = addLink(u.name + "/x", linkIndex, x, nullptr);
                Joint y = x;
                y.name = u.name + "/y";
                y.parent_T_joint = Eigen::Isometry3d::Identity();
                y.axis = axisV;
                y.qIndex = q0 + 1;
                const int ly = addLink(u.name + "/y", lx, y, nullptr);
                Joint theta = y;
                theta.name = u.name + "/theta";
                theta.type = JointType::Continuous;
                theta.axis = u.axis;
                theta.qIndex = q0 + 2;
                modelJointOf[uj] = int(m->joints_.size());
                const int child = addLink(u.child, ly, theta, source);
                stack.emplace_back(u.child, child);
                continue;
            }
            Joint j;
            j.name = u.name;
            j.type = u.type;
            j.parent_T_joint = u.parent_T_joint;
            j.axis = u.axis;
            j.velocity = u.velocity;
            if (auto mi = mimicOf.find(uj); mi != mimicOf.end()) {
                j.multiplier = mi->second.multiplier;
                j.offset = mi->second.offset;
                pendingMimics.emplace_back(int(m->joints_.size()), mi->second.master);
                j.mimicOf = 0; // set below, once the master's model index is known
            } else if (u.type != JointType::Fixed) {
                j.qIndex = qOfUrdfJoint[uj];
            }
            if (u.type == JointType::Continuous) {
                j.lower = -kInf;
                j.upper = kInf;
            } else if (u.type != JointType::Fixed) {
                j.lower = u.lower;
                j.upper = u.upper;
            }
            modelJointOf[uj] = int(m->joints_.size());
            const int child = addLink(u.child, linkIndex, j, source);
            stack.emplace_back(u.child, child);
        }
    }
    if (m->links_.size() !=
        urdf.links.size() + (options.planarBase ? 3 : 0) +
            2 * std::size_t(
                    std::count_if(urdf.joints.begin(), urdf.joints.end(),
                                  [](const UrdfJoint& j) { return j.type == JointType::Planar; })))
        return core::fail(core::badInput("robot '" + urdf.name +
                                         "' has links that are not connected to the root"));
    for (const auto& [joint, master] : pendingMimics) {
        Joint& j = m->joints_[std::size_t(joint)];
        j.mimicOf = modelJointOf[master];
        j.qIndex = m->joints_[std::size_t(j.mimicOf)].qIndex;
    }

    const std::size_t n = m->links_.size();
    m->lower_.resize(nq);
    m->upper_.resize(nq);
    m->velocity_.resize(nq);
    for (const auto& j : m->joints_) {
        if (j.qIndex < 0 || j.mimicOf >= 0) continue;
        m->lower_[j.qIndex] = j.lower;
        m->upper_[j.qIndex] = j.upper;
        m->velocity_[j.qIndex] = j.velocity;
    }
    m->chains_.resize(n);
    m->supports_.resize(n);
    m->movedBy_.assign(n, std::vector<char>(std::size_t(nq), 0));
    m->steps_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Link& l = m->links_[i];
        if (!m->frameByName_.emplace(l.name, int(i)).second)
            return core::fail(core::badInput("robot '" + urdf.name + "': frame name '" + l.name +
                                             "' is used twice (a planar joint's frames?)"));
        if (l.parent >= 0) {
            m->chains_[i] = m->chains_[std::size_t(l.parent)];
            m->supports_[i] = m->supports_[std::size_t(l.parent)];
            m->movedBy_[i] = m->movedBy_[std::size_t(l.parent)];
            const Joint& j = m->joints_[std::size_t(l.joint)];
            if (j.qIndex >= 0) {
                m->supports_[i].push_back(l.joint);
                m->movedBy_[i][std::size_t(j.qIndex)] = 1;
            }
            Step& s = m->steps_[i];
            s.parent = l.parent;
            s.parent_R_joint = j.parent_T_joint.linear();
            s.parent_p_joint = j.parent_T_joint.translation();
            s.axis = j.axis;
            s.q = j.qIndex;
            s.scale = j.multiplier;
            s.offset = j.offset;
            if (j.type == JointType::Fixed)
                s.motion = 0;
            else if (j.type == JointType::Prismatic)
                s.motion = 3;
            else if ((j.axis - Eigen::Vector3d::UnitZ()).norm() < 1e-12)
                s.motion = 1;
            else
                s.motion = 2;
        } else {
            m->steps_[i].parent_R_joint.setIdentity();
            m->steps_[i].parent_p_joint.setZero();
            m->steps_[i].axis = Eigen::Vector3d::UnitZ();
        }
        m->chains_[i].push_back(int(i));
    }

    if (!options.graspFrame.empty()) {
        auto f = m->frame(options.graspFrame);
        if (!f) return core::fail(std::move(f.error()));
        m->graspFrame_ = *f;
    }
    if (auto g = m->resolveGroups(options); !g) return core::fail(std::move(g.error()));
    for (const auto& pose : options.namedPoses) {
        NamedConfiguration c{pose.name, m->neutral(), pose.description};
        for (const auto& [jointName, value] : pose.values) {
            auto qi = m->qIndex(jointName);
            if (!qi)
                return core::fail(
                    std::move(qi.error().within("in named pose '" + pose.name + "'")));
            c.q[*qi] = value;
        }
        if (!m->withinLimits(c.q, 1e-9))
            return core::fail(
                core::badInput("named pose '" + pose.name + "' is outside the joint limits"));
        m->named_.push_back(std::move(c));
    }
    for (const auto& [a, b] : options.selfCollisionPairs) {
        auto fa = m->frame(a);
        if (!fa) return core::fail(std::move(fa.error().within("in a self-collision pair")));
        auto fb = m->frame(b);
        if (!fb) return core::fail(std::move(fb.error().within("in a self-collision pair")));
        if (*fa != *fb) m->selfPairs_.emplace_back(std::min(*fa, *fb), std::max(*fa, *fb));
    }
    std::sort(m->selfPairs_.begin(), m->selfPairs_.end());
    m->selfPairs_.erase(std::unique(m->selfPairs_.begin(), m->selfPairs_.end()),
                        m->selfPairs_.end());
    return std::shared_ptr<const RobotModel>(std::move(m));
}

core::Status RobotModel::resolveGroups(const ModelOptions& options) {
    const bool strict = options.groups.has_value();
    const JointGroupNames names = strict ? *options.groups : tiagoJointGroupNames();
    std::vector<std::string> movable;
    for (const auto& j : joints_)
        if (j.qIndex >= 0 && j.mimicOf < 0) movable.push_back(j.name);
    auto resolve = [&](const std::vector<std::string>& list, const char* role,
                       std::vector<int>& out) -> core::Status {
        for (const auto& name : list) {
            bool found = false;
            for (const auto& j : joints_) {
                if (j.name == name) {
                    found = true;
                    if (j.qIndex >= 0 && j.mimicOf < 0) out.push_back(j.qIndex);
                } else if (j.isVirtual && j.name.size() > name.size() && j.name.starts_with(name) &&
                           j.name[name.size()] == '/') {
                    found = true; // the joints of a planar URDF joint
                    out.push_back(j.qIndex);
                }
            }
            if (!found && strict)
                return core::fail(core::notFound(
                    "joint group '" + std::string(role) + "' names joint '" + name +
                    "', which robot '" + name_ +
                    "' does not have (closest: " + suggestions(name, movable) + ")"));
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return {};
    };
    if (auto r = resolve(names.arm, "arm", groups_.arm); !r) return r;
    if (auto r = resolve(names.torso, "torso", groups_.torso); !r) return r;
    if (auto r = resolve(names.gripper, "gripper", groups_.gripper); !r) return r;
    if (auto r = resolve(names.head, "head", groups_.head); !r) return r;
    if (!names.toolLink.empty()) {
        if (auto f = findFrame(names.toolLink))
            groups_.tool = *f;
        else if (strict)
            return core::fail(std::move(frame(names.toolLink).error().within("the tool link")));
    }
    return {};
}

std::optional<FrameId> RobotModel::findFrame(std::string_view name) const {
    auto it = frameByName_.find(name);
    if (it == frameByName_.end()) return std::nullopt;
    return it->second;
}

Result<FrameId> RobotModel::frame(std::string_view name) const {
    if (auto f = findFrame(name)) return *f;
    std::vector<std::string> names;
    for (const auto& l : links_)
        names.push_back(l.name);
    return core::fail(core::notFound("robot '" + name_ + "' has no frame '" + std::string(name) +
                                     "' (closest: " + suggestions(name, names) + ")"));
}

Result<int> RobotModel::qIndex(std::string_view jointName) const {
    std::vector<std::string> names;
    for (const auto& j : joints_) {
        if (j.name == jointName) {
            if (j.mimicOf >= 0)
                return core::fail(core::badInput("joint '" + j.name + "' mimics joint '" +
                                                 joints_[std::size_t(j.mimicOf)].name +
                                                 "' and has no configuration entry"));
            if (j.qIndex < 0) return core::fail(core::badInput("joint '" + j.name + "' is fixed"));
            return j.qIndex;
        }
        if (j.qIndex >= 0 && j.mimicOf < 0) names.push_back(j.name);
    }
    return core::fail(core::notFound("robot '" + name_ + "' has no joint '" +
                                     std::string(jointName) +
                                     "' (closest: " + suggestions(jointName, names) + ")"));
}

Eigen::VectorXd RobotModel::neutral() const {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(nq_);
    return clamped(q);
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q, double tolerance) const {
    if (q.size() != nq_) return false;
    for (int i = 0; i < nq_; ++i) {
        if (!std::isfinite(q[i])) return false;
        if (q[i] < lower_[i] - tolerance || q[i] > upper_[i] + tolerance) return false;
    }
    return true;
}

Eigen::VectorXd RobotModel::clamped(const Eigen::VectorXd& q) const {
    Eigen::VectorXd out = q;
    for (int i = 0; i < nq_; ++i)
        out[i] = std::clamp(out[i], lower_[i], upper_[i]);
    return out;
}

Result<Eigen::VectorXd> RobotModel::namedConfiguration(std::string_view name) const {
    std::vector<std::string> names;
    for (const auto& c : named_) {
        if (c.name == name) return c.q;
        names.push_back(c.name);
    }
    return core::fail(core::notFound(
        "robot '" + name_ + "' has no named configuration '" + std::string(name) + "'" +
        (names.empty() ? "" : " (closest: " + suggestions(name, names) + ")")));
}

bool RobotModel::moves(int qIndex, FrameId f) const {
    return movedBy_[std::size_t(f)][std::size_t(qIndex)] != 0;
}

// ---------------------------------------------------------------------------------------

KinematicsData::KinematicsData(const RobotModel& model)
    : world_T_frame(std::size_t(model.linkCount()), Eigen::Isometry3d::Identity()) {}

namespace {

inline void step(const RobotModel::Step& s, const double* q,
                 const Eigen::Isometry3d& world_T_parent, Eigen::Isometry3d& out) {
    const Eigen::Matrix3d& Rp = world_T_parent.linear();
    // world_T_joint = world_T_parent * parent_T_joint
    Eigen::Matrix3d R = Rp * s.parent_R_joint;
    Eigen::Vector3d p = world_T_parent.translation() + Rp * s.parent_p_joint;
    // 1 * q + 0 is q to the bit: joints that mimic nothing are not affected.
    const double v = s.motion == 0 ? 0.0 : s.scale * q[s.q] + s.offset;
    switch (s.motion) {
    case 0: break;
    case 1: {
        // Rotation about the local z axis: mix the first two columns.
        const double c = std::cos(v), sn = std::sin(v);
        const Eigen::Vector3d c0 = R.col(0), c1 = R.col(1);
        R.col(0) = c * c0 + sn * c1;
        R.col(1) = c * c1 - sn * c0;
        break;
    }
    case 2: R = R * Eigen::AngleAxisd(v, s.axis).toRotationMatrix(); break;
    case 3: p += R * (s.axis * v); break;
    default: break;
    }
    out.linear() = R;
    out.translation() = p;
}

} // namespace

void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q) {
    const auto& steps = model.steps();
    const double* qd = q.data();
    auto& T = data.world_T_frame;
    T[0].setIdentity();
    for (std::size_t i = 1; i < steps.size(); ++i)
        step(steps[i], qd, T[std::size_t(steps[i].parent)], T[i]);
}

void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q, FrameId frame) {
    const auto& steps = model.steps();
    const double* qd = q.data();
    auto& T = data.world_T_frame;
    T[0].setIdentity();
    for (int i : model.chain(frame)) {
        if (i == 0) continue;
        const auto& s = steps[std::size_t(i)];
        step(s, qd, T[std::size_t(s.parent)], T[std::size_t(i)]);
    }
}

void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q, std::span<const char> frames) {
    const auto& steps = model.steps();
    const double* qd = q.data();
    auto& T = data.world_T_frame;
    T[0].setIdentity();
    for (std::size_t i = 1; i < steps.size(); ++i)
        if (frames[i]) step(steps[i], qd, T[std::size_t(steps[i].parent)], T[i]);
}

void pointJacobian(const RobotModel& model, const KinematicsData& data, FrameId frame,
                   const Eigen::Vector3d& world_p, Eigen::Ref<Eigen::MatrixXd> J) {
    J.setZero();
    for (int ji : model.supportingJoints(frame)) {
        const Joint& j = model.joint(ji);
        const Eigen::Isometry3d& T = data.world_T_frame[std::size_t(j.childLink)];
        // A mimic joint adds multiplier times its motion to the column of the joint it follows.
        const Eigen::Vector3d axis = j.multiplier * (T.linear() * j.axis);
        if (j.type == JointType::Prismatic)
            J.col(j.qIndex).head<3>() += axis;
        else
            J.col(j.qIndex).head<3>() += axis.cross(world_p - T.translation());
    }
}

void frameJacobian(const RobotModel& model, const KinematicsData& data, FrameId frame,
                   Eigen::Ref<Eigen::MatrixXd> J) {
    J.setZero();
    const Eigen::Vector3d p = data.world_T_frame[std::size_t(frame)].translation();
    for (int ji : model.supportingJoints(frame)) {
        const Joint& j = model.joint(ji);
        const Eigen::Isometry3d& T = data.world_T_frame[std::size_t(j.childLink)];
        const Eigen::Vector3d axis = j.multiplier * (T.linear() * j.axis);
        if (j.type == JointType::Prismatic) {
            J.col(j.qIndex).head<3>() += axis;
        } else {
            J.col(j.qIndex).head<3>() += axis.cross(p - T.translation());
            J.col(j.qIndex).tail<3>() += axis;
        }
    }
}

Eigen::VectorXd startConfiguration(const RobotModel& model, double x, double y, double yaw,
                                   std::string_view armPose) {
    Eigen::VectorXd q = model.neutral();
    const std::string_view pose = armPose.empty() ? std::string_view("home") : armPose;
    if (auto named = model.namedConfiguration(pose); named && named->size() == q.size())
        q = *named;
    else if (auto home = model.namedConfiguration("home"); home && home->size() == q.size())
        q = *home;
    if (auto ix = model.qIndex("base_x_joint")) q[*ix] = x;
    if (auto iy = model.qIndex("base_y_joint")) q[*iy] = y;
    if (auto iyaw = model.qIndex("base_yaw_joint")) q[*iyaw] = yaw;
    return q;
}

} // namespace ts::robot
