// SPDX-License-Identifier: Apache-2.0
#pragma once

// The planning dock: live progress of a run (phase, iteration, the current plan with the
// executing action highlighted, learned facts, elapsed time against the budget), the
// inference timeline (one row per iteration) with a chart of solver time per iteration,
// and the animation controls (play, pause, step to the next action, scrub, speed).

#include <memory>
#include <optional>

#include <QColor>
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
class QTabWidget;
class QToolButton;
class QTreeWidget;

namespace ts::widgets {

class Viewport;

/// What one iteration of the loop did, in the words and colour the timeline shows.
struct IterationOutcome {
    enum class Kind { NoPlan, Executed, Failed, NothingToDo };
    Kind kind = Kind::NoPlan;
    QString text; ///< "no plan yet — sampled 2 positions", "executed", "failed: IK hits cube3"
};
[[nodiscard]] IterationOutcome iterationOutcome(const tamp::IterationRecord& it);
/// The timeline's and the chart's colour for an outcome.
[[nodiscard]] QColor outcomeColour(IterationOutcome::Kind kind);

/// Bars of solver seconds per iteration (the thesis's timing tables as a picture), coloured
/// by what the iteration did.
class SolverChart : public QWidget {
    Q_OBJECT
public:
    explicit SolverChart(QWidget* parent = nullptr);
    void setData(const std::vector<double>& seconds,
                 const std::vector<IterationOutcome::Kind>& outcomes);
    [[nodiscard]] const std::vector<IterationOutcome::Kind>& outcomes() const { return outcomes_; }
    void setHighlighted(int index);
    [[nodiscard]] QSize sizeHint() const override { return {300, 120}; }

protected:
    void paintEvent(QPaintEvent*) override;

private:
    std::vector<double> seconds_;
    std::vector<IterationOutcome::Kind> outcomes_;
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
    /// True when the world was edited after the run shown started: the result no longer
    /// describes it (no Apply, no animation over the edited world).
    [[nodiscard]] bool resultStale() const { return result_ && stale_; }
    [[nodiscard]] bool collapsed() const;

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
    /// Forgets the result shown (and cancels and discards a run in progress): another world
    /// was opened.
    void clearResult();
    /// Collapsed: only the buttons, the status and the animation controls show.
    void setCollapsed(bool collapsed);

signals:
    void runningChanged(bool running);
    void message(const QString& text, bool warning);
    void resultAvailable(bool available);
    void collapsedChanged(bool collapsed);

private:
    void onProgress(const tamp::Event& ev);
    void onFinished(std::shared_ptr<const tamp::SolveResult> result, const QString& error);
    void fillTimeline();
    void updateStale();
    void enableResultControls();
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
    QTabWidget* tabs_ = nullptr;
    QToolButton* collapse_ = nullptr;
    QTimer elapsedTimer_;
    QTimer playTimer_;
    QElapsedTimer playClock_;
    double playStart_ = 0.0;
    double time_ = 0.0;
    int selectedIteration_ = -1;
    int resultIndex_ = 0; ///< undo-stack index of the world the result was computed for
    bool stale_ = false;
    bool discardRun_ = false; ///< the run in progress belongs to a world no longer open
    QString resultText_;
    int currentIteration_ = 0;
    std::vector<std::string> livePlan_;
    int liveAction_ = -1;
    std::vector<std::string> culprits_;
};

} // namespace ts::widgets
