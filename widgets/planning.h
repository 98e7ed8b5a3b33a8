// SPDX-License-Identifier: Apache-2.0
#pragma once

// Planning off the GUI thread: a worker object on a QThread runs the task-and-motion loop
// over a copy of the world; the controller (GUI thread) starts runs, forwards the loop's
// events, and cancels by setting the run's CancelToken directly (the worker's event loop is
// busy inside solve(), so a queued "stop" would arrive too late).

#include <atomic>
#include <functional>
#include <memory>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QThread>

#include "core/cancel.h"
#include "core/result.h"
#include "robot/robot_model.h"
#include "tamp/backend.h"
#include "tamp/events.h"
#include "tamp/loop.h"
#include "tamp/task_planner.h"
#include "world/world_file.h"

namespace ts::widgets {

/// Builds the geometric backend over a world copy (runs on the worker thread).
using BackendFactory =
    std::function<core::Result<std::unique_ptr<tamp::Backend>>(const world::WorldDocument&)>;
using PlannerFactory = std::function<std::unique_ptr<tamp::TaskPlanner>()>;

/// The bundled TIAGo, loaded once (thread-safe) and shared by the planner, the view and the
/// replay; immutable.
[[nodiscard]] const core::Result<robot::RobotModelPtr>& tiagoModel();

/// The engine's geometric backend with the bundled TIAGo.
[[nodiscard]] BackendFactory defaultBackendFactory();

class PlanningController : public QObject {
    Q_OBJECT
public:
    explicit PlanningController(QObject* parent = nullptr);
    ~PlanningController() override;

    void setBackendFactory(BackendFactory f) { backendFactory_ = std::move(f); }
    void setPlannerFactory(PlannerFactory f) { plannerFactory_ = std::move(f); }

    /// Starts a run over a copy of `world` (its goals, pins and planner settings). False
    /// (with `error`) when a run is active or the goals do not parse.
    bool start(const world::WorldDocument& world, const QString& worldName, QString* error);
    /// Sets the cancel flag; the loop stops within its polling interval.
    void cancel();
    [[nodiscard]] bool running() const { return running_; }
    [[nodiscard]] std::shared_ptr<const tamp::SolveResult> lastResult() const { return last_; }
    /// Milliseconds from the last cancel() to the moment the worker's loop returned
    /// (steady-clock stamps taken on each thread; -1 when the last run was not cancelled).
    [[nodiscard]] double lastCancelLatencyMs() const { return cancelLatencyMs_; }
    /// Milliseconds from the last cancel() to finished() on the GUI thread (adds the
    /// event-queue delay to the above; -1 when the last run was not cancelled).
    [[nodiscard]] double lastCancelToFinishedMs() const { return cancelToFinishedMs_; }
    /// Seconds since the current run started.
    [[nodiscard]] double elapsed() const { return running_ ? clock_.elapsed() / 1000.0 : 0.0; }

signals:
    void started();
    void progress(const ts::tamp::Event& event);
    /// `result` is null when the run could not start (error says why).
    void finished(std::shared_ptr<const ts::tamp::SolveResult> result, const QString& error);

private:
    QThread thread_;
    QObject* worker_ = nullptr; // lives on thread_
    BackendFactory backendFactory_;
    PlannerFactory plannerFactory_;
    core::CancelSource cancel_;
    bool running_ = false;
    std::shared_ptr<const tamp::SolveResult> last_;
    QElapsedTimer clock_;
    /// steady_clock nanoseconds of the last cancel() of the current run, 0: none. Written on
    /// the GUI thread, read on the worker.
    std::shared_ptr<std::atomic<std::int64_t>> cancelStamp_;
    double cancelLatencyMs_ = -1;
    double cancelToFinishedMs_ = -1;
    int runSerial_ = 0;
};

} // namespace ts::widgets
