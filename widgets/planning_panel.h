// SPDX-License-Identifier: Apache-2.0
#pragma once

// The planning dock: live progress of a run (phase, iteration, the current plan with the
// executing action highlighted, learned facts, elapsed time against the budget), the
// inference timeline (one row per iteration) with a chart of solver time per iteration,
// and the animation controls (play, pause, step to the next action, scrub, speed).

#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include "document.h"
#include "planning.h"
#include "render/draw_data.h"
#include "tamp/replay.h"
#include "world_draw.h"

class QComboBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSlider;
class QTreeWidget;

namespace ts::widgets {

class Viewport;

/// Bars of solver seconds per iteration (the thesis's timing tables as a picture).
class SolverChart : public QWidget {
    Q_OBJECT
public:
    explicit SolverChart(QWidget* parent = nullptr);
    void setData(const std::vector<double>& seconds, const std::vector<bool>& failed);
    void setHighlighted(int index);
    [[nodiscard]] QSize sizeHint() const override { return {300, 120}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::vector<double> seconds_;
    std::vector<bool> failed_;
    int highlighted_ = -1;
};

class PlanningPanel : public QWidget {
    Q_OBJECT
public:
    PlanningPanel(Document* doc, Viewport* viewport, QWidget* parent = nullptr);
    ~PlanningPanel() override;

    [[nodiscard]] PlanningController* controller() { return &controller_; }
    /// The replay of the result shown (null without one): what the animation draws.
    [[nodiscard]] const tamp::Replay* replay() const { return replay_ ? &*replay_ : nullptr; }
    [[nodiscard]] std::shared_ptr<const tamp::SolveResult> result() const { return result_; }
    [[nodiscard]] double time() const { return time_; }
    [[nodiscard]] int selectedIteration() const { return selectedIteration_; }

public slots:
    bool plan();
    void cancel();
    void play();
    void pause();
    void stepToNextAction();
    void setTime(double t);
    /// Writes the world's final state (item poses and supports, robot base) as one command.
    bool applyResult();
    void showTimelineRow(int row);

signals:
    void runningChanged(bool running);
    void message(const QString& text, bool warning);
    void resultAvailable(bool available);

private:
    void onProgress(const tamp::Event& ev);
    void onFinished(std::shared_ptr<const tamp::SolveResult> result, const QString& error);
    void fillTimeline();
    void tick();
    void updateTimeLabel();
    [[nodiscard]] double duration() const { return replay_ ? replay_->duration() : 0.0; }
    /// The replay at time_ (computed once per time).
    [[nodiscard]] const tamp::ReplayState& frame() const;
    void clearReplay();
    void options(WorldDrawOptions& o) const;
    void overlay(render::DrawData& out);

    Document* doc_;
    QPointer<Viewport> viewport_; ///< owned by the main window, which may delete it first
    PlanningController controller_;
    std::optional<tamp::Replay> replay_;
    mutable std::optional<std::pair<double, tamp::ReplayState>> frame_; ///< (time, state)
    std::shared_ptr<const tamp::SolveResult> result_;
    std::shared_ptr<const tamp::ExecutionRecord> record_;
    world::WorldDocument before_; ///< the world the run started from

    QLabel* status_ = nullptr;
    QProgressBar* budget_ = nullptr;
    QListWidget* plan_ = nullptr;
    QListWidget* facts_ = nullptr;
    QTreeWidget* timeline_ = nullptr;
    SolverChart* chart_ = nullptr;
    QPushButton* planButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QPushButton* playButton_ = nullptr;
    QPushButton* stepButton_ = nullptr;
    QPushButton* applyButton_ = nullptr;
    QSlider* slider_ = nullptr;
    QComboBox* speed_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QTimer elapsedTimer_;
    QTimer playTimer_;
    QElapsedTimer playClock_;
    double playStart_ = 0.0;
    double time_ = 0.0;
    int selectedIteration_ = -1;
    int currentIteration_ = 0;
    std::vector<std::string> livePlan_;
    int liveAction_ = -1;
    std::vector<std::string> culprits_;
};

} // namespace ts::widgets
