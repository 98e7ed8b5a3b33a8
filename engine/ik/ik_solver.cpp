// SPDX-License-Identifier: Apache-2.0
#include "ik/ik_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <set>

#include <nlopt.h>

namespace ts::ik {

using robot::FrameId;
using robot::JointType;

const char* toString(IkMode mode) {
    switch (mode) {
    case IkMode::Arm: return "arm";
    case IkMode::ArmTorso: return "arm+torso";
    case IkMode::WholeBody: return "whole-body";
    }
    return "unknown";
}

const char* toString(IkStatus status) {
    switch (status) {
    case IkStatus::Success: return "success";
    case IkStatus::NoSolution: return "no solution";
    case IkStatus::CollidesWithReference: return "collides with the reference";
    case IkStatus::CollidesWithObjects: return "collides with objects";
    case IkStatus::Cancelled: return "cancelled";
    }
    return "unknown";
}

std::string IkResult::describe(const DistanceQuery* query) const {
    std::string out = std::string("IK ") + toString(status);
    if (!collidingObstacles.empty()) {
        out += ":";
        for (std::size_t i = 0; i < collidingObstacles.size(); ++i) {
            out += i ? ", " : " ";
            out += query ? query->obstacleName(collidingObstacles[i])
                         : "#" + std::to_string(collidingObstacles[i]);
        }
    }
    if (status != IkStatus::Success && status != IkStatus::Cancelled) {
        char buf[96];
        std::snprintf(buf, sizeof buf, " (best: %.1f mm, %.2f deg)", positionError * 1e3,
                      orientationError * 180.0 / M_PI);
        out += buf;
    }
    return out;
}

namespace {

constexpr double kRotationWeight = 0.1;   // LM weight of rad against m
constexpr double kObjectiveScale = 100.0; // SLSQP objective scale (f ~ 1e-4 at 1 mm)
constexpr double kTrustRevolute = 0.35;   // rad per SQP round
constexpr double kTrustPrismatic = 0.15;  // m per SQP round
constexpr int kLmIterations = 40;
constexpr double kClearanceTarget = 0.05; // x d_safe: the clearance phase's hinge
constexpr int kClearanceExtraSteps = 3;   // clearance steps after the first free one
constexpr double kStallRatio = 0.95;      // violation kept over a window: not converging

// The budget counts this thread's CPU time: on a loaded machine a wall-clock budget would
// measure the other processes. Cancellation is checked at the same points.
using core::threadCpuSeconds;

class CpuDeadline {
public:
    CpuDeadline(double seconds, const core::CancelToken& token)
        : start_(threadCpuSeconds()), budget_(seconds > 0 ? seconds : 1e300), token_(token) {}
    [[nodiscard]] double elapsed() const { return threadCpuSeconds() - start_; }
    [[nodiscard]] bool stop() const { return token_.cancelled() || elapsed() >= budget_; }

private:
    double start_;
    double budget_;
    const core::CancelToken& token_;
};

} // namespace

struct IkSolver::Impl {
    explicit Impl(const robot::RobotModel& m) : model(m), kin(m), J(6, m.nq()), Jp(3, m.nq()) {}

    const robot::RobotModel& model;
    robot::KinematicsData kin;
    Eigen::MatrixXd J, Jp;
    std::vector<int> active;
    std::vector<char> isActive;
    std::vector<char> movingLinks; // [link]: moved by an active joint
    std::vector<FrameId> fingers;
    // Whole-body seeds: arm postures (the model's named configurations that hold the frame
    // away from the body) with the frame's pose in the base frame at each.
    struct Posture {
        Eigen::VectorXd q;
        Eigen::Isometry3d base_T_frame;
    };
    std::vector<Posture> postures;
    IkOptions opt;
    int iterations = 0;

    // Current request.
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d targetR = Eigen::Matrix3d::Identity();
    FrameId frame = -1;
    Eigen::VectorXd q; // full configuration scratch

    // --- pose error -------------------------------------------------------------------
    // e = [p_t - p; omega] with R_t = exp(omega) R.
    void poseError(const Eigen::VectorXd& full, Eigen::Matrix<double, 6, 1>& e) {
        robot::forwardKinematics(model, kin, full, frame);
        const Eigen::Isometry3d& T = kin.world_T_frame[std::size_t(frame)];
        e.head<3>() = target.translation() - T.translation();
        Eigen::Quaterniond qe(targetR * T.linear().transpose());
        if (qe.w() < 0) qe.coeffs() *= -1;
        const Eigen::Vector3d v = qe.vec();
        const double s = v.norm();
        e.tail<3>() =
            s < 1e-12 ? Eigen::Vector3d(2 * v) : Eigen::Vector3d(2 * std::atan2(s, qe.w()) / s * v);
    }
    bool within(const Eigen::Matrix<double, 6, 1>& e) const {
        return e.head<3>().norm() <= opt.positionTolerance &&
               e.tail<3>().norm() <= opt.orientationTolerance;
    }
    static double energy(const Eigen::Matrix<double, 6, 1>& e) {
        return 0.5 * (e.head<3>().squaredNorm() + kRotationWeight * e.tail<3>().squaredNorm());
    }

    void clampActive(Eigen::VectorXd& full) const {
        for (int i : active)
            full[i] = std::clamp(full[i], model.lowerLimits()[i], model.upperLimits()[i]);
    }

    // --- Levenberg-Marquardt (Sugihara 2011: lambda = E + small bias) ------------------
    bool levenbergMarquardt(Eigen::VectorXd& full, int maxIterations, double& finalEnergy) {
        const int n = int(active.size());
        Eigen::Matrix<double, 6, 1> e, en;
        Eigen::MatrixXd Ja(6, n), H(n, n);
        Eigen::VectorXd g(n), dq(n);
        Eigen::VectorXd trial = full;
        Eigen::Matrix<double, 6, 1> w;
        w << 1, 1, 1, kRotationWeight, kRotationWeight, kRotationWeight;
        poseError(full, e);
        double E = energy(e);
        int stalls = 0;
        for (int it = 0; it < maxIterations; ++it) {
            ++iterations;
            if (within(e)) {
                finalEnergy = E;
                return true;
            }
            robot::frameJacobian(model, kin, frame, J);
            for (int k = 0; k < n; ++k)
                Ja.col(k) = J.col(active[std::size_t(k)]);
            const double lambda = E + 1e-9;
            H.noalias() = Ja.transpose() * w.asDiagonal() * Ja;
            H.diagonal().array() += lambda;
            g.noalias() = Ja.transpose() * (w.asDiagonal() * e);
            dq = H.ldlt().solve(g);
            trial = full;
            for (int k = 0; k < n; ++k)
                trial[active[std::size_t(k)]] += dq[k];
            clampActive(trial);
            poseError(trial, en);
            const double En = energy(en);
            if (En < E) {
                stalls = En > 0.95 * E ? stalls + 1 : 0;
                full = trial;
                e = en;
                E = En;
                if (stalls > 4) break;
            } else {
                // The clamped step did not help: take a shorter step along it.
                bool improved = false;
                for (double scale = 0.5; scale > 0.05; scale *= 0.5) {
                    trial = full;
                    for (int k = 0; k < n; ++k)
                        trial[active[std::size_t(k)]] += scale * dq[k];
                    clampActive(trial);
                    poseError(trial, en);
                    const double Es = energy(en);
                    if (Es < E) {
                        full = trial;
                        e = en;
                        E = Es;
                        improved = true;
                        break;
                    }
                }
                if (!improved) {
                    poseError(full, e); // restore kin for the caller
                    break;
                }
            }
        }
        finalEnergy = E;
        return within(e);
    }

    // --- SLSQP objective: scale * (0.5 |dp|^2 + w (3 - tr(R R_t^T))) + alpha * sum t ----
    struct SqpContext {
        Impl* self;
        const std::vector<LinkContact>* contacts;
        const std::vector<Eigen::VectorXd>* gradients; // d sd / d q_active, per contact
        Eigen::VectorXd q0;                            // active linearisation point
        std::vector<int> slack; // per contact: index of its slack variable in x, or -1
        double alpha = 0;
        int n = 0;
        int m = 0; // slack variables
    };

    double objective(const double* x, double* grad, const SqpContext& c) {
        ++iterations;
        for (int k = 0; k < c.n; ++k)
            q[active[std::size_t(k)]] = x[k];
        robot::forwardKinematics(model, kin, q, frame);
        const Eigen::Isometry3d& T = kin.world_T_frame[std::size_t(frame)];
        const Eigen::Vector3d dp = T.translation() - target.translation();
        const Eigen::Matrix3d M = T.linear() * targetR.transpose();
        const double wr = kRotationWeight;
        double f = kObjectiveScale * (0.5 * dp.squaredNorm() + wr * (3.0 - M.trace()));
        for (int k = 0; k < c.m; ++k)
            f += c.alpha * x[c.n + k];
        if (grad) {
            robot::frameJacobian(model, kin, frame, J);
            const Eigen::Vector3d v(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
            for (int k = 0; k < c.n; ++k) {
                const auto col = J.col(active[std::size_t(k)]);
                grad[k] = kObjectiveScale * (col.head<3>().dot(dp) - wr * col.tail<3>().dot(v));
            }
            for (int k = 0; k < c.m; ++k)
                grad[c.n + k] = c.alpha;
        }
        return f;
    }

    static double objectiveThunk(unsigned, const double* x, double* grad, void* data) {
        auto* c = static_cast<SqpContext*>(data);
        return c->self->objective(x, grad, *c);
    }

    // c_k(x) = d_safe - (sd_k + g_k . (q - q0)) - t_k <= 0. Only the pairs violated at the
    // linearisation point have a slack t_k (the hinge term of thesis 5.3); the others start
    // feasible and stay hard constraints, which keeps the QP small (SLSQP is dense in x).
    // Shared by both SLSQP contexts (same fields); `dsafe` is the distance each pair keeps.
    template <class Context>
    static void linearisedDistances(unsigned m, double* result, unsigned nx, const double* x,
                                    double* grad, const Context* c, double dsafe) {
        for (unsigned k = 0; k < m; ++k) {
            const Eigen::VectorXd& g = (*c->gradients)[k];
            const int t = c->slack[k];
            double lin = (*c->contacts)[k].distance;
            for (int i = 0; i < c->n; ++i)
                lin += g[i] * (x[i] - c->q0[i]);
            result[k] = dsafe - lin - (t >= 0 ? x[t] : 0.0);
            if (grad) {
                double* row = grad + std::size_t(k) * nx;
                std::fill(row, row + nx, 0.0);
                for (int i = 0; i < c->n; ++i)
                    row[i] = -g[i];
                if (t >= 0) row[t] = -1.0;
            }
        }
    }

    static void constraintThunk(unsigned m, double* result, unsigned nx, const double* x,
                                double* grad, void* data) {
        auto* c = static_cast<SqpContext*>(data);
        linearisedDistances(m, result, nx, x, grad, c, c->self->opt.safetyDistance);
    }

    // Runs (and destroys) a configured SLSQP problem from x; on success its active joints
    // go into `full`, clamped to their limits. False on a library failure.
    bool optimizeInto(nlopt_opt o, std::vector<double>& x, Eigen::VectorXd& full) {
        double fmin = 0;
        const nlopt_result rc = nlopt_optimize(o, x.data(), &fmin);
        nlopt_destroy(o);
        if (rc < 0 && rc != NLOPT_ROUNDOFF_LIMITED) return false;
        for (std::size_t k = 0; k < active.size(); ++k)
            full[active[k]] = x[k];
        clampActive(full);
        return true;
    }

    // One SLSQP run. Without contacts it is the kinematic polish. Returns false on a
    // library failure (the caller keeps the previous configuration).
    bool slsqp(Eigen::VectorXd& full, const std::vector<LinkContact>& contacts,
               const std::vector<Eigen::VectorXd>& gradients, double alpha, bool trustRegion,
               int maxEval) {
        const int n = int(active.size());
        const int mc = int(contacts.size());
        std::vector<int> slack(std::size_t(mc), -1);
        int m = 0;
        for (int k = 0; k < mc; ++k)
            if (contacts[std::size_t(k)].distance < opt.safetyDistance)
                slack[std::size_t(k)] = n + m++;
        const unsigned nx = unsigned(n + m);
        nlopt_opt o = nlopt_create(NLOPT_LD_SLSQP, nx);
        if (!o) return false;
        std::vector<double> lb(nx), ub(nx), x(nx);
        SqpContext c{this,  &contacts, &gradients, Eigen::VectorXd(n), std::move(slack),
                     alpha, n,         m};
        for (int k = 0; k < n; ++k) {
            const int i = active[std::size_t(k)];
            const double qi = full[i];
            c.q0[k] = qi;
            double lo = model.lowerLimits()[i], hi = model.upperLimits()[i];
            if (trustRegion) {
                const double r = model.jointOfQ(i).type == JointType::Prismatic ? kTrustPrismatic
                                                                                : kTrustRevolute;
                lo = std::max(lo, qi - r);
                hi = std::min(hi, qi + r);
            }
            lb[std::size_t(k)] = lo;
            ub[std::size_t(k)] = hi;
            x[std::size_t(k)] = std::clamp(qi, lo, hi);
        }
        for (int k = 0; k < mc; ++k) {
            const int t = c.slack[std::size_t(k)];
            if (t < 0) continue;
            lb[std::size_t(t)] = 0;
            ub[std::size_t(t)] = 10;
            x[std::size_t(t)] = opt.safetyDistance - contacts[std::size_t(k)].distance;
        }
        q = full;
        nlopt_set_lower_bounds(o, lb.data());
        nlopt_set_upper_bounds(o, ub.data());
        nlopt_set_min_objective(o, &Impl::objectiveThunk, &c);
        if (mc > 0) {
            std::vector<double> tol(std::size_t(mc), 1e-9);
            nlopt_add_inequality_mconstraint(o, unsigned(mc), &Impl::constraintThunk, &c,
                                             tol.data());
        }
        nlopt_set_xtol_rel(o, 1e-10);
        nlopt_set_ftol_abs(o, 1e-16);
        nlopt_set_maxeval(o, maxEval);
        return optimizeInto(o, x, full);
    }

    // --- clearance step on the pose manifold ----------------------------------------
    // Once the frame is on the target but some pairs are closer than d_safe, the penalty
    // rounds trade pose error for clearance and the polish gives it back. This QP keeps the
    // pose instead (its linearisation as equality constraints, J dq = e) and minimises the
    // hinge terms sum t_k of the linearised pairs inside a trust region of radius `radius`
    // (rad; m x kTrustPrismatic / kTrustRevolute for prismatic joints).
    struct ClearanceContext {
        Impl* self;
        const std::vector<LinkContact>* contacts;
        const std::vector<Eigen::VectorXd>* gradients;
        Eigen::VectorXd q0;
        Eigen::Matrix<double, 6, Eigen::Dynamic> Ja; // pose Jacobian, active columns
        Eigen::Matrix<double, 6, 1> e0;              // pose error at q0
        std::vector<int> slack;
        double target = 0; // the hinge's distance
        int n = 0;
        int m = 0;
    };
    static constexpr double kClearanceRegulariser = 1e-3;

    static double clearanceObjective(unsigned nx, const double* x, double* grad, void* data) {
        auto* c = static_cast<ClearanceContext*>(data);
        double f = 0;
        for (int i = 0; i < c->n; ++i) {
            const double d = x[i] - c->q0[i];
            f += 0.5 * kClearanceRegulariser * d * d;
            if (grad) grad[i] = kClearanceRegulariser * d;
        }
        for (unsigned k = unsigned(c->n); k < nx; ++k) {
            f += x[k];
            if (grad) grad[k] = 1.0;
        }
        return f;
    }

    static void clearanceConstraints(unsigned m, double* result, unsigned nx, const double* x,
                                     double* grad, void* data) {
        auto* c = static_cast<ClearanceContext*>(data);
        linearisedDistances(m, result, nx, x, grad, c, c->target);
    }

    // h(x) = J (x - q0) - e0 = 0: the pose error after the step vanishes to first order.
    static void clearancePose(unsigned m, double* result, unsigned nx, const double* x,
                              double* grad, void* data) {
        auto* c = static_cast<ClearanceContext*>(data);
        for (unsigned r = 0; r < m; ++r) {
            double v = -c->e0[r];
            for (int i = 0; i < c->n; ++i)
                v += c->Ja(r, i) * (x[i] - c->q0[i]);
            result[r] = v;
            if (grad) {
                double* row = grad + std::size_t(r) * nx;
                std::fill(row, row + nx, 0.0);
                for (int i = 0; i < c->n; ++i)
                    row[i] = c->Ja(r, i);
            }
        }
    }

    /// One clearance QP from `full` (on the pose, with contacts/gradients linearised there);
    /// writes the step's end into `full`. False on a library failure.
    bool clearanceStep(Eigen::VectorXd& full, const std::vector<LinkContact>& contacts,
                       const std::vector<Eigen::VectorXd>& gradients, double hinge, double radius) {
        const int n = int(active.size());
        const int mc = int(contacts.size());
        ClearanceContext c{this,
                           &contacts,
                           &gradients,
                           Eigen::VectorXd(n),
                           Eigen::Matrix<double, 6, Eigen::Dynamic>(6, n),
                           Eigen::Matrix<double, 6, 1>::Zero(),
                           std::vector<int>(std::size_t(mc), -1),
                           hinge,
                           n,
                           0};
        for (int k = 0; k < mc; ++k)
            if (contacts[std::size_t(k)].distance < hinge) c.slack[std::size_t(k)] = n + c.m++;
        if (c.m == 0) return true;
        poseError(full, c.e0);
        robot::frameJacobian(model, kin, frame, J);
        for (int k = 0; k < n; ++k)
            c.Ja.col(k) = J.col(active[std::size_t(k)]);
        const unsigned nx = unsigned(n + c.m);
        nlopt_opt o = nlopt_create(NLOPT_LD_SLSQP, nx);
        if (!o) return false;
        std::vector<double> lb(nx), ub(nx), x(nx);
        for (int k = 0; k < n; ++k) {
            const int i = active[std::size_t(k)];
            const double qi = full[i];
            c.q0[k] = qi;
            const double r = model.jointOfQ(i).type == JointType::Prismatic
                                 ? radius * kTrustPrismatic / kTrustRevolute
                                 : radius;
            lb[std::size_t(k)] = std::max(model.lowerLimits()[i], qi - r);
            ub[std::size_t(k)] = std::min(model.upperLimits()[i], qi + r);
            x[std::size_t(k)] = std::clamp(qi, lb[std::size_t(k)], ub[std::size_t(k)]);
        }
        for (int k = 0; k < mc; ++k) {
            const int t = c.slack[std::size_t(k)];
            if (t < 0) continue;
            lb[std::size_t(t)] = 0;
            ub[std::size_t(t)] = 10;
            x[std::size_t(t)] = hinge - contacts[std::size_t(k)].distance;
        }
        nlopt_set_lower_bounds(o, lb.data());
        nlopt_set_upper_bounds(o, ub.data());
        nlopt_set_min_objective(o, &Impl::clearanceObjective, &c);
        std::vector<double> tol(std::size_t(mc), 1e-9), ptol(6, 1e-9);
        nlopt_add_inequality_mconstraint(o, unsigned(mc), &Impl::clearanceConstraints, &c,
                                         tol.data());
        nlopt_add_equality_mconstraint(o, 6, &Impl::clearancePose, &c, ptol.data());
        nlopt_set_xtol_rel(o, 1e-8);
        nlopt_set_maxeval(o, 40);
        return optimizeInto(o, x, full);
    }
};

IkSolver::IkSolver(robot::RobotModelPtr model, IkOptions options)
    : model_(std::move(model)), options_(std::move(options)),
      impl_(std::make_unique<Impl>(*model_)) {
    configure();
}
IkSolver::~IkSolver() = default;
IkSolver::IkSolver(IkSolver&&) noexcept = default;
IkSolver& IkSolver::operator=(IkSolver&&) noexcept = default;

void IkSolver::setOptions(const IkOptions& options) {
    options_ = options;
    configure();
}

void IkSolver::configure() {
    const robot::RobotModel& m = *model_;
    const FrameId frame = m.graspFrame() >= 0 ? m.graspFrame() : m.linkCount() - 1;
    active_.clear();
    for (int ji : m.supportingJoints(frame)) {
        const robot::Joint& j = m.joint(ji);
        if (j.isVirtual && options_.mode != IkMode::WholeBody) continue;
        if (options_.mode == IkMode::Arm && j.type == JointType::Prismatic && !j.isVirtual)
            continue;
        active_.push_back(j.qIndex);
    }
    std::sort(active_.begin(), active_.end());
    impl_->active = active_;
    impl_->isActive.assign(std::size_t(m.nq()), 0);
    for (int i : active_)
        impl_->isActive[std::size_t(i)] = 1;
    impl_->movingLinks.assign(std::size_t(m.linkCount()), 0);
    for (FrameId f = 0; f < m.linkCount(); ++f)
        for (int i : active_)
            if (m.moves(i, f)) impl_->movingLinks[std::size_t(f)] = 1;
    impl_->opt = options_;
    impl_->postures.clear();
    if (options_.mode == IkMode::WholeBody && m.nq() >= 3 && m.joint(0).isVirtual) {
        robot::KinematicsData kin(m);
        for (const auto& named : m.namedConfigurations()) {
            Eigen::VectorXd q = named.q;
            q[0] = q[1] = q[2] = 0;
            robot::forwardKinematics(m, kin, q);
            const Eigen::Isometry3d& T = kin.world_T_frame[std::size_t(frame)];
            if (T.translation().head<2>().norm() < 0.35) continue; // folded in
            bool duplicate = false;
            for (const auto& p : impl_->postures)
                duplicate = duplicate || (p.q - q).cwiseAbs().maxCoeff() < 1e-6;
            if (!duplicate) impl_->postures.push_back({q, T});
        }
    }
    impl_->fingers = options_.fingerLinks;
    if (impl_->fingers.empty() && m.graspFrame() >= 0) {
        // Links hanging on a prismatic joint below the grasp frame's parent: the fingers.
        const FrameId hand = m.link(m.graspFrame()).parent;
        for (FrameId f = 0; f < m.linkCount(); ++f) {
            auto chain = m.chain(f);
            const bool belowHand = std::find(chain.begin(), chain.end(), hand) != chain.end();
            if (!belowHand || f == hand) continue;
            for (int ji : m.supportingJoints(f))
                if (m.joint(ji).type == JointType::Prismatic && !m.joint(ji).isVirtual &&
                    std::find(chain.begin(), chain.end(), m.joint(ji).parentLink) != chain.end() &&
                    m.joint(ji).parentLink == hand)
                    impl_->fingers.push_back(f);
        }
    }
}

std::pair<double, double> IkSolver::poseError(const Eigen::VectorXd& q,
                                              const Eigen::Isometry3d& world_T_target,
                                              FrameId frame) {
    Impl& s = *impl_;
    s.frame = frame >= 0 ? frame : model_->graspFrame();
    s.target = world_T_target;
    s.targetR = world_T_target.linear();
    Eigen::Matrix<double, 6, 1> e;
    s.poseError(q, e);
    return {e.head<3>().norm(), e.tail<3>().norm()};
}

namespace {

struct CollisionSummary {
    std::vector<ObstacleKey> obstacles; // sd < 0, sorted unique
    bool self = false;
    bool hitsReference = false;
    int newObjects = 0;
    double penetration = 0; // sum of depths
    double violation = 0;   // sum of max(0, d_safe - sd)
    [[nodiscard]] bool free() const { return obstacles.empty() && !self; }
};

} // namespace

IkResult IkSolver::solve(const IkRequest& request, core::Rng& rng, DistanceQuery* query,
                         const core::CancelToken& token) {
    const robot::RobotModel& m = *model_;
    Impl& s = *impl_;
    const CpuDeadline deadline(options_.timeBudget, token);
    IkResult result;
    s.iterations = 0;
    s.frame = request.frame >= 0 ? request.frame : m.graspFrame();
    s.target = request.world_T_target;
    s.targetR = request.world_T_target.linear();
    Eigen::VectorXd seed = request.seed.size() == m.nq() ? request.seed : m.neutral();
    seed = m.clamped(seed);
    s.q = seed;
    result.q = seed;
    if (s.frame < 0 || active_.empty()) {
        result.status = IkStatus::NoSolution;
        return result;
    }

    std::vector<LinkContact> contacts;
    std::vector<Eigen::VectorXd> gradients;
    std::vector<LinkContact> relevant;
    const double dsafe = options_.safetyDistance;

    auto isFinger = [&](FrameId f) {
        return std::find(s.fingers.begin(), s.fingers.end(), f) != s.fingers.end();
    };
    // Contacts at `full` (full FK first), without the grasped-object/finger pairs.
    auto queryContacts = [&](const Eigen::VectorXd& full, double margin) {
        robot::forwardKinematics(m, s.kin, full);
        contacts.clear();
        query->distances(s.kin, margin, s.movingLinks, contacts);
        relevant.clear();
        for (const auto& c : contacts) {
            const bool moves = s.movingLinks[std::size_t(c.link)] ||
                               (c.otherLink >= 0 && s.movingLinks[std::size_t(c.otherLink)]);
            if (!moves) continue; // the solver cannot change this pair
            if (c.otherLink < 0 && request.grasped && c.obstacle == *request.grasped &&
                isFinger(c.link))
                continue;
            relevant.push_back(c);
        }
    };
    auto summarise = [&]() {
        CollisionSummary sum;
        for (const auto& c : relevant) {
            sum.violation += std::max(0.0, dsafe - c.distance);
            if (c.distance >= 0) continue;
            sum.penetration -= c.distance;
            if (c.otherLink >= 0)
                sum.self = true;
            else
                sum.obstacles.push_back(c.obstacle);
        }
        std::sort(sum.obstacles.begin(), sum.obstacles.end());
        sum.obstacles.erase(std::unique(sum.obstacles.begin(), sum.obstacles.end()),
                            sum.obstacles.end());
        for (ObstacleKey k : sum.obstacles) {
            if (request.reference && k == *request.reference)
                sum.hitsReference = true;
            else if (std::find(request.alreadyBlocking.begin(), request.alreadyBlocking.end(), k) ==
                     request.alreadyBlocking.end())
                ++sum.newObjects;
        }
        return sum;
    };
    auto linearise = [&]() {
        // d sd / dq = -n . J_link(p_link) + n . J_other(p_other); kin holds full FK.
        gradients.assign(relevant.size(), Eigen::VectorXd::Zero(Eigen::Index(active_.size())));
        for (std::size_t k = 0; k < relevant.size(); ++k) {
            const auto& c = relevant[k];
            robot::pointJacobian(m, s.kin, c.link, c.pointOnLink, s.Jp);
            Eigen::VectorXd& g = gradients[k];
            for (std::size_t a = 0; a < active_.size(); ++a)
                g[Eigen::Index(a)] = -c.normal.dot(s.Jp.col(active_[a]));
            if (c.otherLink >= 0) {
                robot::pointJacobian(m, s.kin, c.otherLink, c.pointOnOther, s.Jp);
                for (std::size_t a = 0; a < active_.size(); ++a)
                    g[Eigen::Index(a)] += c.normal.dot(s.Jp.col(active_[a]));
            }
        }
    };

    // Whole-body seeds: the base behind the target along its approach axis, facing it, with
    // the target on the arm's (right) side.
    // Whole-body seeds from an arm posture: the base placed so that the posture's frame
    // lands on the target with its approach axis turned onto the target's (thesis 6.1.1:
    // the base seeded near the target); the torso takes up the height difference. Later
    // rounds perturb the posture and the placement.
    auto postureSeed = [&](Eigen::VectorXd& full, int k) -> bool {
        if (s.postures.empty()) return false;
        const auto& posture = s.postures[std::size_t(k) % s.postures.size()];
        const int round = k / int(s.postures.size());
        const double noise = round == 0 ? 0.0 : std::min(0.6, 0.15 * round);
        for (int i : active_) {
            if (i < 3) continue;
            const double lo = m.lowerLimits()[i], hi = m.upperLimits()[i];
            double v = posture.q[i];
            if (noise > 0)
                v +=
                    rng.normal(0, m.jointOfQ(i).type == JointType::Prismatic ? 0.3 * noise : noise);
            full[i] = std::clamp(v, lo, hi);
        }
        const Eigen::Isometry3d& B = posture.base_T_frame;
        const Eigen::Vector3d p = s.target.translation();
        const Eigen::Vector3d a = s.targetR.col(0), an = B.linear().col(0);
        double yaw = 0;
        if (std::hypot(a.x(), a.y()) > 0.3 && std::hypot(an.x(), an.y()) > 0.3) {
            yaw = std::atan2(a.y(), a.x()) - std::atan2(an.y(), an.x());
        } else {
            // A top grasp (or a posture pointing down): face the target from where the
            // robot stands, with the posture's frame direction towards it.
            const double heading = std::atan2(p.y() - seed[1], p.x() - seed[0]);
            yaw = heading - std::atan2(B.translation().y(), B.translation().x());
        }
        if (round > 0) yaw += rng.uniform(-0.3, 0.3);
        const double c = std::cos(yaw), sn = std::sin(yaw);
        double bx = p.x() - (c * B.translation().x() - sn * B.translation().y());
        double by = p.y() - (sn * B.translation().x() + c * B.translation().y());
        if (round > 0) {
            bx += rng.uniform(-0.08, 0.08);
            by += rng.uniform(-0.08, 0.08);
        }
        full[0] = bx;
        full[1] = by;
        full[2] = yaw;
        // Height: move the prismatic joints (the torso) by the difference.
        for (int i : active_)
            if (i >= 3 && m.jointOfQ(i).type == JointType::Prismatic &&
                std::abs(m.jointOfQ(i).axis.z()) > 0.9) {
                full[i] = std::clamp(full[i] + (p.z() - B.translation().z()), m.lowerLimits()[i],
                                     m.upperLimits()[i]);
                break;
            }
        return true;
    };

    auto sampleSeed = [&](Eigen::VectorXd& full, int attempt) {
        for (int i : active_) {
            const double lo = m.lowerLimits()[i], hi = m.upperLimits()[i];
            if (std::isfinite(lo) && std::isfinite(hi))
                full[i] = rng.uniform(lo, hi);
            else
                full[i] = seed[i] + rng.uniform(-M_PI, M_PI);
        }
        if (options_.mode == IkMode::WholeBody && m.nq() >= 3 && m.joint(0).isVirtual) {
            const Eigen::Vector3d p = s.target.translation();
            Eigen::Vector3d approach = s.targetR.col(0);
            double heading = std::hypot(approach.x(), approach.y()) > 1e-3
                                 ? std::atan2(approach.y(), approach.x())
                                 : std::atan2(p.y() - seed[1], p.x() - seed[0]);
            if (attempt % 4 == 3) heading = std::atan2(p.y() - seed[1], p.x() - seed[0]);
            const double yaw = heading + rng.uniform(-0.5, 0.7);
            const double d = rng.uniform(options_.baseDistanceMin, options_.baseDistanceMax);
            const double side = rng.uniform(-0.35, 0.05); // arm on the right
            full[0] = p.x() - d * std::cos(yaw) + side * std::sin(yaw);
            full[1] = p.y() - d * std::sin(yaw) - side * std::cos(yaw);
            full[2] = yaw;
        }
    };

    Eigen::VectorXd q = seed;
    Eigen::VectorXd bestQ = seed;
    double bestEnergy = std::numeric_limits<double>::infinity();
    std::optional<CollisionSummary> bestSummary;
    Eigen::VectorXd bestCollidingQ;
    int collisionAttempts = 0;

    auto better = [&](const CollisionSummary& a, const CollisionSummary& b) {
        // Thesis 6.1.1: fewest new objects in contact, not the reference; then least depth.
        if (a.self != b.self) return !a.self;
        if (a.hitsReference != b.hitsReference) return !a.hitsReference;
        if (a.newObjects != b.newObjects) return a.newObjects < b.newObjects;
        if (a.obstacles.size() != b.obstacles.size())
            return a.obstacles.size() < b.obstacles.size();
        return a.penetration < b.penetration;
    };

    auto finish = [&](IkStatus status, const Eigen::VectorXd& qf) {
        result.status = status;
        result.q = qf;
        const auto [pe, oe] = poseError(qf, request.world_T_target, s.frame);
        result.positionError = pe;
        result.orientationError = oe;
        result.iterations = s.iterations;
        result.seconds = deadline.elapsed();
        return result;
    };

    // Trust-region descent of the violation along the pose manifold (Impl::clearanceStep),
    // each step projected back onto the pose by LM. A step is kept only when the exact
    // violation falls; success is the exact check (no pair below 0).
    auto clearancePhase = [&](const Eigen::VectorXd& start) -> std::optional<Eigen::VectorXd> {
        const double margin = dsafe + options_.contactMargin;
        // The hinge at a fraction of d_safe: pairs between it and d_safe do not compete with
        // the penetrating ones (success is sd >= 0).
        double target = kClearanceTarget * dsafe;
        auto merit = [&]() {
            double v = 0;
            for (const auto& c : relevant)
                v += std::max(0.0, target - c.distance);
            return v;
        };
        Eigen::VectorXd cq = start;
        queryContacts(cq, margin);
        CollisionSummary cur = summarise();
        if (cur.free()) return cq;
        double curMerit = merit();
        linearise();
        std::vector<LinkContact> cqContacts = relevant;
        std::vector<Eigen::VectorXd> cqGradients = gradients;
        double radius = 0.1;
        std::vector<double> history; // curMerit before each step
        // Once collision-free, a few more steps build clearance towards d_safe (a goal that
        // only just clears the furniture is hard for the motion planner to reach); only
        // collision-free steps are kept then.
        std::optional<Eigen::VectorXd> found;
        int extra = 0;
        for (int step = 0; step < options_.clearanceSteps && radius > 2e-3 && !deadline.stop();
             ++step) {
            if (found && ++extra > kClearanceExtraSteps) break;
            history.push_back(curMerit);
            // Stuck in a local minimum of the violation: four steps gained under 1 - ratio.
            if (step >= 4 && curMerit > kStallRatio * history[std::size_t(step - 4)]) break;
            Eigen::VectorXd trial = cq;
            if (!s.clearanceStep(trial, cqContacts, cqGradients, target, radius)) break;
            double Et = 0;
            if (!s.levenbergMarquardt(trial, 10, Et)) {
                radius *= 0.5;
                continue;
            }
            queryContacts(trial, margin);
            CollisionSummary now = summarise();
            if (now.free() && !found) {
                found = trial;
                target = dsafe;
                curMerit = merit();
                history.assign(std::size_t(step + 1), curMerit);
                cq = trial;
                linearise();
                cqContacts = relevant;
                cqGradients = gradients;
                continue;
            }
            if (!found && better(now, *bestSummary)) {
                bestSummary = now;
                bestCollidingQ = trial;
            }
            const double nowMerit = merit();
            if (found && !now.free()) {
                radius *= 0.5;
            } else if (nowMerit < curMerit - 1e-7) {
                if (found) found = trial;
                cq = trial;
                curMerit = nowMerit;
                linearise();
                cqContacts = relevant;
                cqGradients = gradients;
                radius = std::min(2 * radius, kTrustRevolute);
            } else {
                radius *= 0.5;
            }
        }
        return found;
    };

    const int first = std::max(0, request.firstAttempt);
    for (int attempt = first; attempt < first + options_.maxAttempts; ++attempt) {
        if (attempt > first && deadline.stop()) break;
        result.attempts = attempt - first + 1;
        if (options_.mode == IkMode::WholeBody && !s.postures.empty()) {
            // The caller's seed first when its base is near the target, then the postures
            // placed at the target, with a uniform sample every fourth attempt.
            const Eigen::Vector2d d(s.target.translation().x() - seed[0],
                                    s.target.translation().y() - seed[1]);
            const bool callerFirst = d.norm() <= 1.2;
            const int k = attempt - (callerFirst ? 1 : 0);
            if (k >= 0) {
                if (k % 4 == 3 || !postureSeed(q, k - k / 4)) sampleSeed(q, attempt);
            }
        } else {
            if (attempt > 0) sampleSeed(q, attempt);
            if (attempt == 0 && options_.mode == IkMode::WholeBody) {
                // Keep the caller's base unless it is far from the target.
                const Eigen::Vector2d d(s.target.translation().x() - q[0],
                                        s.target.translation().y() - q[1]);
                if (d.norm() > 1.2) sampleSeed(q, attempt);
            }
        }
        double E = 0;
        bool ok = s.levenbergMarquardt(q, kLmIterations, E);
        if (!ok && E < 1e-4) {
            // Stalled close to the pose (typically on a joint limit): SLSQP handles the bounds
            // as active constraints, then LM finishes.
            if (s.slsqp(q, {}, {}, 0.0, false, 60)) ok = s.levenbergMarquardt(q, 30, E);
        }
        if (E < bestEnergy) {
            bestEnergy = E;
            bestQ = q;
        }
        if (!ok) continue;
        if (!query) return finish(IkStatus::Success, q);

        // Collision-aware rounds (SQP with penalty continuation).
        queryContacts(q, dsafe + options_.contactMargin);
        CollisionSummary sum = summarise();
        if (sum.free()) return finish(IkStatus::Success, q);
        if (!bestSummary || better(sum, *bestSummary)) {
            bestSummary = sum;
            bestCollidingQ = q;
        }
        ++collisionAttempts;
        Eigen::VectorXd x = q;
        // The attempt's configuration on the pose with the least violation: where the
        // clearance phase starts.
        Eigen::VectorXd posedQ = q;
        double posedViolation = sum.violation;
        std::vector<double> roundViolation; // posedViolation after each round
        double alpha = options_.penaltyInitial;
        for (int round = 0; round < options_.penaltyRounds && !deadline.stop(); ++round) {
            // Early abort: two rounds that lowered the violation on the pose by less than
            // kStallRatio hand over to the clearance phase (which only ever continues from
            // the best configuration, so nothing converged is lost).
            if (options_.clearanceSteps > 0 && round >= 2 &&
                posedViolation > kStallRatio * roundViolation[std::size_t(round - 2)])
                break;
            linearise();
            if (!s.slsqp(x, relevant, gradients, alpha, true, 150)) break;
            double Ex = 0;
            Eigen::VectorXd polished = x;
            const bool posed = s.levenbergMarquardt(polished, 10, Ex);
            queryContacts(posed ? polished : x, dsafe + options_.contactMargin);
            CollisionSummary now = summarise();
            if (posed) {
                if (now.free()) return finish(IkStatus::Success, polished);
                if (better(now, *bestSummary)) {
                    bestSummary = now;
                    bestCollidingQ = polished;
                }
                if (now.violation < posedViolation) {
                    posedViolation = now.violation;
                    posedQ = polished;
                }
                queryContacts(x, dsafe + options_.contactMargin);
                now = summarise();
            }
            if (now.violation > 1e-6) alpha *= options_.penaltyGrowth;
            roundViolation.push_back(posedViolation);
        }
        if (options_.clearanceSteps > 0 && !deadline.stop()) {
            if (auto solved = clearancePhase(posedQ)) return finish(IkStatus::Success, *solved);
        }
        if (collisionAttempts >= options_.collisionAttempts) break;
    }
    if (token.cancelled()) return finish(IkStatus::Cancelled, bestQ);
    if (bestSummary && !bestSummary->self) {
        finish(bestSummary->hitsReference ? IkStatus::CollidesWithReference
                                          : IkStatus::CollidesWithObjects,
               bestCollidingQ);
        result.collidingObstacles = bestSummary->obstacles;
        return result;
    }
    finish(IkStatus::NoSolution, bestSummary ? bestCollidingQ : bestQ);
    result.selfCollision = bestSummary && bestSummary->self;
    return result;
}

} // namespace ts::ik
