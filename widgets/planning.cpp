// SPDX-License-Identifier: Apache-2.0
#include "planning.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/solve_request.h"
#include "tamp/world_robot.h"

namespace ts::widgets {

namespace {
std::int64_t steadyNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
} // namespace

const core::Result<robot::RobotModelPtr>& tiagoModel() {
    static const auto model = robot::tiago::loadTiago();
    return model;
}

BackendFactory defaultBackendFactory() {
    return [](const world::WorldDocument& world) -> core::Result<std::unique_ptr<tamp::Backend>> {
        // The world's <robot urdf> (issue 18), else the bundled TIAGo: what `tamp solve` uses.
        auto model = world.robotDescription.empty() ? tiagoModel()
                                                    : tamp::worldRobot(world.robotDescription);
        if (!model) return core::fail(model.error());
        tamp::GeometricOptions options;
        options.topGrasp = world.planner.topGraspAllowed;
        options.sideGrasp = world.planner.sideGraspAllowed;
        auto backend = tamp::GeometricBackend::create(world, *model, world.planner.seed, options);
        if (!backend) return core::fail(backend.error());
        return std::unique_ptr<tamp::Backend>(std::move(*backend));
    };
}

PlanningController::PlanningController(QObject* parent) : QObject(parent) {
    backendFactory_ = defaultBackendFactory();
    plannerFactory_ = [] { return tamp::makePddlPlanner(); };
    worker_ = new QObject;
    worker_->moveToThread(&thread_);
    connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    thread_.setObjectName(QStringLiteral("planning"));
    thread_.start();
}

PlanningController::~PlanningController() {
    cancel_.cancel();
    thread_.quit();
    thread_.wait();
}

void PlanningController::cancel() {
    if (!running_ || !cancelStamp_) return;
    std::int64_t none = 0;
    // The first cancel of a run counts; pressing Cancel again does not restart the clock.
    cancelStamp_->compare_exchange_strong(none, steadyNs());
    cancel_.cancel();
}

bool PlanningController::start(const world::WorldDocument& world, const QString& worldName,
                               QString* error) {
    if (running_) {
        if (error) *error = tr("A plan is already being computed.");
        return false;
    }
    if (world.goals.empty()) {
        if (error) *error = tr("The world has no goals. Use “Set goal” to add one.");
        return false;
    }
    // The one solve request (engine): the same options as `tamp solve` on this world.
    auto made = tamp::solveOptions(world);
    if (!made) {
        if (error) *error = QString::fromStdString(made.error().format());
        return false;
    }
    auto domain = tamp::loadTiagoDomain();
    if (!domain) {
        if (error) *error = QString::fromStdString(domain.error().format());
        return false;
    }
    cancel_ = core::CancelSource();
    cancelStamp_ = std::make_shared<std::atomic<std::int64_t>>(0);
    cancelLatencyMs_ = -1;
    cancelToFinishedMs_ = -1;
    running_ = true;
    clock_.start();
    const int serial = ++runSerial_;
    tamp::SolveOptions options = std::move(*made);
    options.cancel = cancel_.token();
    options.worldName = worldName.toStdString();
    emit started();

    // Everything the worker needs is copied into the job; it shares nothing with the GUI.
    auto job = [this, serial, stamp = cancelStamp_, copy = world, options = std::move(options),
                domainText = std::move(*domain), backendFactory = backendFactory_,
                plannerFactory = plannerFactory_]() {
        std::shared_ptr<tamp::SolveResult> result;
        QString failure;
        try {
            auto backend = backendFactory(copy);
            auto planner = plannerFactory ? plannerFactory() : nullptr;
            if (!backend) {
                failure = QString::fromStdString(backend.error().format());
            } else if (!planner) {
                failure = tr("this build has no PDDL planner");
            } else {
                auto sink = [this](const tamp::Event& ev) {
                    QMetaObject::invokeMethod(
                        this, [this, ev] { emit progress(ev); }, Qt::QueuedConnection);
                };
                result = std::make_shared<tamp::SolveResult>(
                    tamp::solve(**backend, *planner, domainText, options, sink));
            }
        } catch (const std::exception& e) {
            failure = tr("internal error while planning: %1").arg(QString::fromUtf8(e.what()));
        } catch (...) {
            failure = tr("internal error while planning");
        }
        const std::int64_t endNs = steadyNs();
        QMetaObject::invokeMethod(
            this,
            [this, serial, result, failure, stamp, endNs] {
                if (serial != runSerial_) return;
                running_ = false;
                if (const std::int64_t c = stamp->load(); c != 0) {
                    cancelLatencyMs_ = std::max<std::int64_t>(0, endNs - c) / 1e6;
                    cancelToFinishedMs_ = (steadyNs() - c) / 1e6;
                }
                last_ = result;
                emit finished(result, failure);
            },
            Qt::QueuedConnection);
    };
    QMetaObject::invokeMethod(worker_, std::move(job), Qt::QueuedConnection);
    return true;
}

} // namespace ts::widgets
