// SPDX-License-Identifier: Apache-2.0
#include "planning_panel.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QSplitter>
#include <QTabWidget>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "commands.h"
#include "render/scene_draw.h"
#include "tamp/symbolic_state.h"
#include "viewport.h"
#include "world_draw.h"

namespace ts::widgets {

namespace {
QString qs(const std::string& s) {
    return QString::fromStdString(s);
}
constexpr int kSliderSteps = 1000;

QString phaseOf(const tamp::Event& ev) {
    switch (ev.kind) {
    case tamp::EventKind::IterationStarted:
    case tamp::EventKind::PlanFound:
    case tamp::EventKind::NoPlan: return QObject::tr("task search");
    case tamp::EventKind::ActionStarted: {
        const QString a = qs(ev.text);
        if (a.startsWith(QStringLiteral("(pick")) || a.startsWith(QStringLiteral("(place")))
            return QObject::tr("IK and arm path");
        if (a.startsWith(QStringLiteral("(move_base"))) return QObject::tr("base path");
        if (a.startsWith(QStringLiteral("(move_arm"))) return QObject::tr("arm path");
        return QObject::tr("executing");
    }
    case tamp::EventKind::ActionSucceeded: return QObject::tr("executing");
    case tamp::EventKind::ActionFailed:
    case tamp::EventKind::FactLearned:
    case tamp::EventKind::PosesSampled: return QObject::tr("inference");
    case tamp::EventKind::Finished: return QObject::tr("finished");
    }
    return {};
}
} // namespace

// ---- iteration outcomes --------------------------------------------------------------

IterationOutcome iterationOutcome(const tamp::IterationRecord& it) {
    using Kind = IterationOutcome::Kind;
    if (!it.failedAction.empty()) {
        const QString why = it.failure.empty() ? qs(it.failedAction) : qs(it.failure);
        return {Kind::Failed, QObject::tr("failed: %1").arg(why)};
    }
    if (!it.plan.empty()) return {Kind::Executed, QObject::tr("executed")};
    if (it.planStatus == tamp::PlanStatus::Solved)
        return {Kind::NothingToDo, QObject::tr("nothing to do: the goal holds")};
    // No task plan from what is known so far: the loop samples more positions and retries.
    QString text;
    switch (it.planStatus) {
    case tamp::PlanStatus::Timeout:
        text = QObject::tr("no plan: the task planner timed out");
        break;
    case tamp::PlanStatus::Cancelled: text = QObject::tr("no plan: cancelled"); break;
    case tamp::PlanStatus::Failed: text = QObject::tr("no plan: the task planner failed"); break;
    default: text = QObject::tr("no plan yet"); break;
    }
    if (!it.sampled.empty())
        text += it.sampled.size() == 1
                    ? QObject::tr(" — sampled 1 position")
                    : QObject::tr(" — sampled %1 positions").arg(it.sampled.size());
    return {Kind::NoPlan, text};
}

QColor outcomeColour(IterationOutcome::Kind kind) {
    switch (kind) {
    case IterationOutcome::Kind::Executed: return {0x2e, 0x8b, 0x3a};    // green: it ran
    case IterationOutcome::Kind::Failed: return {0xc0, 0x39, 0x2b};      // red: geometry said no
    case IterationOutcome::Kind::NothingToDo: return {0x2e, 0x8b, 0x3a}; // green
    case IterationOutcome::Kind::NoPlan: break;
    }
    return {0x8a, 0x8f, 0x98}; // grey: only the task search ran, nothing was tried
}

// ---- SolverChart ---------------------------------------------------------------------

SolverChart::SolverChart(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("solverChart"));
    setMinimumHeight(90);
}

void SolverChart::setData(const std::vector<double>& seconds,
                          const std::vector<IterationOutcome::Kind>& outcomes) {
    seconds_ = seconds;
    outcomes_ = outcomes;
    update();
}

void SolverChart::setHighlighted(int index) {
    highlighted_ = index;
    update();
}

void SolverChart::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF area = QRectF(rect()).adjusted(44, 8, -8, -22);
    p.setPen(palette().text().color());
    if (seconds_.empty()) {
        p.drawText(rect(), Qt::AlignCenter,
                   tr("Solver time per iteration appears here after planning."));
        return;
    }
    const double maxS = std::max(1e-3, *std::ranges::max_element(seconds_));
    // Round the axis up to 1, 2 or 5 × 10^k.
    const double mag = std::pow(10.0, std::floor(std::log10(maxS)));
    double top = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= maxS) {
            top = m * mag;
            break;
        }
    QFont small = font();
    small.setPointSizeF(std::max(6.0, small.pointSizeF() - 1.5));
    p.setFont(small);
    for (int i = 0; i <= 4; ++i) {
        const double v = top * i / 4.0;
        const double y = area.bottom() - area.height() * i / 4.0;
        p.setPen(QColor(128, 128, 128, 60));
        p.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
        p.setPen(palette().text().color());
        p.drawText(QRectF(0, y - 8, 40, 16), Qt::AlignRight | Qt::AlignVCenter,
                   v < 0.1 ? QString::number(v * 1000, 'g', 3) + QStringLiteral(" ms")
                           : QString::number(v, 'g', 3) + QStringLiteral(" s"));
    }
    const int n = int(seconds_.size());
    const double slot = area.width() / n;
    for (int i = 0; i < n; ++i) {
        const double h = area.height() * seconds_[std::size_t(i)] / top;
        const QRectF bar(area.left() + i * slot + slot * 0.15, area.bottom() - h, slot * 0.7, h);
        QColor c = i < int(outcomes_.size()) ? outcomeColour(outcomes_[std::size_t(i)])
                                             : QColor(0x3b, 0x7d, 0xd8);
        if (i == highlighted_) c = c.darker(140);
        p.fillRect(bar, c);
        if (slot > 14)
            p.drawText(QRectF(area.left() + i * slot, area.bottom() + 2, slot, 16),
                       Qt::AlignHCenter | Qt::AlignTop, QString::number(i + 1));
    }
    p.drawText(QRectF(area.left(), area.bottom() + 2, area.width(), 18),
               Qt::AlignRight | Qt::AlignTop,
               slot > 14 ? QString() : tr("%n iterations", nullptr, n));
}

// ---- PlanningPanel -------------------------------------------------------------------

PlanningPanel::PlanningPanel(Document* doc, Viewport* viewport, QWidget* parent)
    : QWidget(parent), doc_(doc), viewport_(viewport) {
    setObjectName(QStringLiteral("planningPanel"));
    auto* v = new QVBoxLayout(this);
    // Tight margins: at 1024×700 the dock has about 200 pixels for all of this.
    v->setContentsMargins(6, 4, 6, 4);
    v->setSpacing(4);
    auto* buttons = new QHBoxLayout;
    planButton_ = new QPushButton(tr("Plan"));
    planButton_->setObjectName(QStringLiteral("planButton"));
    cancelButton_ = new QPushButton(tr("Cancel"));
    cancelButton_->setObjectName(QStringLiteral("cancelButton"));
    cancelButton_->setEnabled(false);
    applyButton_ = new QPushButton(tr("Apply result"));
    applyButton_->setObjectName(QStringLiteral("applyButton"));
    applyButton_->setEnabled(false);
    applyButton_->setToolTip(tr("Move the items to their final poses (one undoable step)"));
    budget_ = new QProgressBar;
    budget_->setRange(0, 1000);
    budget_->setValue(0);
    budget_->setFormat(tr("elapsed"));
    collapse_ = new QToolButton;
    collapse_->setObjectName(QStringLiteral("collapseButton"));
    collapse_->setCheckable(true);
    collapse_->setAutoRaise(true);
    collapse_->setArrowType(Qt::DownArrow);
    collapse_->setToolTip(tr("Hide the timeline and the live plan (the dock shrinks to its "
                             "buttons, the 3-D view grows)"));
    connect(collapse_, &QToolButton::toggled, this, &PlanningPanel::setCollapsed);
    // One row for the run: the buttons, the budget between them, the collapse arrow.
    buttons->addWidget(planButton_);
    buttons->addWidget(cancelButton_);
    buttons->addWidget(budget_, 1);
    buttons->addWidget(applyButton_);
    buttons->addWidget(collapse_);
    v->addLayout(buttons);
    status_ = new QLabel(tr("Set goals, then press Plan."));
    status_->setObjectName(QStringLiteral("planStatus"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // Word wrap makes the label height-for-width, and the dock's scroll area then sizes the
    // panel to its preferred height (a scroll bar in a 200-pixel dock) instead of letting the
    // timeline shrink. Two lines are always there; the full text is also in the log.
    {
        QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Minimum);
        policy.setHeightForWidth(false);
        status_->setSizePolicy(policy);
        status_->setMinimumHeight(2 * status_->fontMetrics().lineSpacing() + 2);
    }
    v->addWidget(status_);

    // The animation controls sit under the status, so they stay visible however small the
    // dock is; below them two tabs: the timeline beside its chart, and the live plan and facts.
    auto* anim = new QHBoxLayout;
    playButton_ = new QPushButton(tr("Play"));
    playButton_->setObjectName(QStringLiteral("playButton"));
    stepButton_ = new QPushButton(tr("Next action"));
    stepButton_->setObjectName(QStringLiteral("stepButton"));
    slider_ = new QSlider(Qt::Horizontal);
    slider_->setObjectName(QStringLiteral("timeSlider"));
    slider_->setRange(0, kSliderSteps);
    speed_ = new QComboBox;
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 8.0})
        speed_->addItem(QStringLiteral("%1×").arg(s), s);
    speed_->setCurrentIndex(3);
    timeLabel_ = new QLabel(QStringLiteral("0.0 / 0.0 s"));
    anim->addWidget(playButton_);
    anim->addWidget(stepButton_);
    anim->addWidget(slider_, 1);
    anim->addWidget(speed_);
    anim->addWidget(timeLabel_);
    v->addLayout(anim);

    auto* live = new QWidget;
    auto* lg = new QGridLayout(live);
    lg->setContentsMargins(0, 0, 0, 0);
    lg->addWidget(new QLabel(tr("Current plan")), 0, 0);
    lg->addWidget(new QLabel(tr("Learned facts")), 0, 1);
    plan_ = new QListWidget;
    plan_->setObjectName(QStringLiteral("currentPlan"));
    facts_ = new QListWidget;
    facts_->setObjectName(QStringLiteral("learnedFacts"));
    lg->addWidget(plan_, 1, 0);
    lg->addWidget(facts_, 1, 1);

    timeline_ = new QTreeWidget;
    timeline_->setObjectName(QStringLiteral("timeline"));
    timeline_->setRootIsDecorated(false);
    timeline_->setColumnCount(6);
    timeline_->setHeaderLabels(
        {tr("#"), tr("Outcome"), tr("Solver"), tr("Failed action"), tr("Learned"), tr("Sampled")});
    timeline_->header()->setSectionResizeMode(QHeaderView::Interactive);
    connect(timeline_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        showTimelineRow(item ? timeline_->indexOfTopLevelItem(item) : -1);
    });
    chart_ = new SolverChart;
    auto* history = new QSplitter(Qt::Horizontal);
    history->addWidget(timeline_);
    history->addWidget(chart_);
    history->setStretchFactor(0, 3);
    history->setStretchFactor(1, 2);
    tabs_ = new QTabWidget;
    tabs_->setObjectName(QStringLiteral("planningTabs"));
    tabs_->setDocumentMode(true);
    tabs_->addTab(history, tr("Timeline"));
    tabs_->addTab(live, tr("Live plan and facts"));
    // The panes share the height by their stretch, not by the lists' tall size hints.
    for (QWidget* w : {static_cast<QWidget*>(plan_), static_cast<QWidget*>(facts_),
                       static_cast<QWidget*>(timeline_), static_cast<QWidget*>(chart_)}) {
        w->setMinimumHeight(60);
        w->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
    }
    v->addWidget(tabs_, 1);
    for (QWidget* w : {static_cast<QWidget*>(playButton_), static_cast<QWidget*>(stepButton_),
                       static_cast<QWidget*>(slider_)})
        w->setEnabled(false);

    connect(planButton_, &QPushButton::clicked, this, &PlanningPanel::plan);
    connect(cancelButton_, &QPushButton::clicked, this, &PlanningPanel::cancel);
    connect(applyButton_, &QPushButton::clicked, this, &PlanningPanel::applyResult);
    connect(playButton_, &QPushButton::clicked, this, [this] {
        if (playTimer_.isActive())
            pause();
        else
            play();
    });
    connect(stepButton_, &QPushButton::clicked, this, &PlanningPanel::stepToNextAction);
    connect(slider_, &QSlider::sliderMoved, this, [this](int pos) {
        pause();
        setTime(duration() * pos / kSliderSteps);
    });
    connect(&controller_, &PlanningController::progress, this, &PlanningPanel::onProgress);
    connect(&controller_, &PlanningController::finished, this, &PlanningPanel::onFinished);
    elapsedTimer_.setInterval(100);
    connect(&elapsedTimer_, &QTimer::timeout, this, [this] {
        const double budget = std::max(1.0, doc_->world().planner.timeBudget);
        budget_->setValue(int(1000 * std::min(1.0, controller_.elapsed() / budget)));
        budget_->setFormat(
            tr("%1 s of %2 s").arg(controller_.elapsed(), 0, 'f', 1).arg(budget, 0, 'f', 0));
    });
    playTimer_.setInterval(33);
    connect(&playTimer_, &QTimer::timeout, this, &PlanningPanel::tick);
    // A result belongs to the world and the edit state it was computed for: another world
    // (open, new, revert, recover: the undo history starts over) forgets it, an edit marks it
    // out of date, undoing back to that state makes it current again.
    connect(doc_, &Document::worldReset, this, [this] {
        if (doc_->undoStack()->count() == 0) clearResult();
    });
    connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &PlanningPanel::updateStale);
    viewport_->setHooks([this](WorldDrawOptions& o) { options(o); },
                        [this](render::DrawData& d) { overlay(d); });
}

PlanningPanel::~PlanningPanel() {
    // The hooks capture this panel; a viewport that outlives it must not call them.
    if (viewport_) viewport_->setHooks({}, {});
}

bool PlanningPanel::plan() {
    if (controller_.running()) return false;
    QString why;
    before_ = doc_->snapshot();
    const QString name = doc_->filePath().isEmpty() ? doc_->displayName() : doc_->filePath();
    // A new run replaces the old result at once: nothing of it stays applicable.
    clearResult();
    if (!controller_.start(before_, name, &why)) {
        status_->setText(tr("Cannot plan: %1").arg(why));
        emit message(tr("Cannot plan: %1").arg(why), true);
        return false;
    }
    resultIndex_ = doc_->undoStack()->index();
    discardRun_ = false;
    tabs_->setCurrentIndex(1); // watch the live plan while it runs
    planButton_->setEnabled(false);
    cancelButton_->setEnabled(true);
    status_->setText(tr("Planning…"));
    elapsedTimer_.start();
    emit runningChanged(true);
    emit message(tr("Planning %n goal(s) with seed %1", nullptr, int(before_.goals.size()))
                     .arg(before_.planner.seed),
                 false);
    return true;
}

void PlanningPanel::setCollapsed(bool collapsed) {
    if (collapse_->isChecked() != collapsed) {
        collapse_->setChecked(collapsed); // comes back here through toggled()
        return;
    }
    tabs_->setVisible(!collapsed);
    collapse_->setArrowType(collapsed ? Qt::RightArrow : Qt::DownArrow);
    emit collapsedChanged(collapsed);
}

bool PlanningPanel::collapsed() const {
    return collapse_->isChecked();
}

void PlanningPanel::clearResult() {
    if (controller_.running()) {
        discardRun_ = true;
        controller_.cancel();
    }
    pause();
    const bool had = result_ != nullptr;
    result_.reset();
    record_.reset();
    clearReplay();
    stale_ = false;
    resultText_.clear();
    livePlan_.clear();
    liveAction_ = -1;
    culprits_.clear();
    selectedIteration_ = -1;
    plan_->clear();
    facts_->clear();
    timeline_->clear();
    chart_->setData({}, {});
    chart_->setHighlighted(-1);
    budget_->setValue(0);
    budget_->setFormat(tr("elapsed"));
    time_ = 0.0;
    updateTimeLabel();
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(0);
    }
    if (!controller_.running()) status_->setText(tr("Set goals, then press Plan."));
    enableResultControls();
    if (had) emit resultAvailable(false);
    if (viewport_) viewport_->refresh();
}

void PlanningPanel::updateStale() {
    if (!result_) return;
    const bool stale = doc_->undoStack()->index() != resultIndex_;
    if (stale == stale_) return;
    stale_ = stale;
    if (stale_) pause();
    status_->setText(stale_ ? tr("Out of date: the world was edited after this plan was made. "
                                 "Plan again (or undo the edits to see it).\n%1")
                                  .arg(resultText_)
                            : resultText_);
    enableResultControls();
    if (viewport_) viewport_->refresh();
}

void PlanningPanel::enableResultControls() {
    const bool current = result_ && !stale_;
    const bool animatable = current && duration() > 0;
    for (QWidget* w : {static_cast<QWidget*>(playButton_), static_cast<QWidget*>(stepButton_),
                       static_cast<QWidget*>(slider_)})
        w->setEnabled(animatable);
    // Apply only what changes the world: a solved run with at least one action.
    applyButton_->setEnabled(current && result_->status == tamp::SolveStatus::Solved &&
                             !result_->record.executedPlan.empty() && replay_);
}

void PlanningPanel::cancel() {
    if (!controller_.running()) return;
    controller_.cancel();
    status_->setText(tr("Cancelling…"));
}

void PlanningPanel::onProgress(const tamp::Event& ev) {
    currentIteration_ = ev.iteration;
    switch (ev.kind) {
    case tamp::EventKind::PlanFound:
        livePlan_ = ev.plan;
        liveAction_ = -1;
        plan_->clear();
        for (const auto& a : livePlan_)
            plan_->addItem(qs(a));
        break;
    case tamp::EventKind::ActionStarted:
    case tamp::EventKind::ActionSucceeded:
    case tamp::EventKind::ActionFailed:
        liveAction_ = ev.actionIndex;
        for (int i = 0; i < plan_->count(); ++i) {
            QListWidgetItem* row = plan_->item(i);
            QFont f = row->font();
            f.setBold(i == liveAction_);
            row->setFont(f);
            if (i < liveAction_ ||
                (i == liveAction_ && ev.kind == tamp::EventKind::ActionSucceeded))
                row->setForeground(QColor(0x2e, 0x8b, 0x3a));
            else if (i == liveAction_ && ev.kind == tamp::EventKind::ActionFailed)
                row->setForeground(QColor(0xc0, 0x39, 0x2b));
            else
                row->setForeground(palette().text());
        }
        if (ev.kind == tamp::EventKind::ActionFailed) culprits_ = ev.names;
        if (liveAction_ >= 0 && liveAction_ < plan_->count())
            plan_->scrollToItem(plan_->item(liveAction_));
        break;
    case tamp::EventKind::FactLearned: facts_->addItem(qs(ev.text)); break;
    default: break;
    }
    status_->setText(
        tr("Iteration %1 — %2\n%3").arg(ev.iteration).arg(phaseOf(ev), qs(tamp::describe(ev))));
    emit message(qs(tamp::describe(ev)), false);
}

void PlanningPanel::onFinished(std::shared_ptr<const tamp::SolveResult> result,
                               const QString& error) {
    elapsedTimer_.stop();
    planButton_->setEnabled(true);
    cancelButton_->setEnabled(false);
    emit runningChanged(false);
    if (discardRun_) {
        // The run was for a world that is no longer open.
        discardRun_ = false;
        status_->setText(tr("Set goals, then press Plan."));
        return;
    }
    if (!result) {
        status_->setText(tr("Planning could not run: %1").arg(error));
        emit message(tr("Planning could not run: %1").arg(error), true);
        return;
    }
    result_ = result;
    record_ = std::shared_ptr<const tamp::ExecutionRecord>(result_, &result_->record);
    replay_.emplace(record_, before_.scene, before_.robot,
                    viewport_ ? viewport_->robotModel() : robot::RobotModelPtr{});
    frame_.reset();
    const bool solved = result_->status == tamp::SolveStatus::Solved;
    const bool nothingToDo = solved && result_->record.executedPlan.empty();
    QString text;
    switch (result_->status) {
    case tamp::SolveStatus::Solved:
        text = nothingToDo ? tr("The goal already holds: nothing to do (checked in %1 s).")
                                 .arg(result_->record.totals.wall, 0, 'f', 2)
                           : tr("Solved in %1 s: %n action(s), %2 iteration(s).", nullptr,
                                int(result_->record.executedPlan.size()))
                                 .arg(result_->record.totals.wall, 0, 'f', 2)
                                 .arg(result_->record.totals.iterations);
        break;
    case tamp::SolveStatus::Cancelled:
        text = tr("Cancelled: the loop stopped %1 ms after Cancel.")
                   .arg(controller_.lastCancelLatencyMs(), 0, 'f', 0);
        break;
    case tamp::SolveStatus::Timeout: text = tr("Timeout: %1").arg(qs(result_->message)); break;
    case tamp::SolveStatus::Unsolvable:
        text = tr("Unreachable goal: %1").arg(qs(result_->message));
        break;
    case tamp::SolveStatus::GaveUp:
        text = tr("Gave up (nothing proved): %1").arg(qs(result_->message));
        break;
    default: text = tr("Failed: %1").arg(qs(result_->message)); break;
    }
    // The loop plans (attached_to ITEM OWNER); say how far each pinned item ended from its pin.
    if (solved && !nothingToDo && replay_) {
        const tamp::ReplayState end = replay_->at(replay_->duration());
        for (const auto& g : doc_->world().goals) {
            if (!g.pin) continue;
            const Id id = toId(g.item());
            const auto target = doc_->pinnedWorldPose(id);
            const auto* e = doc_->scene().find(toEntityId(id));
            if (!target || !e || std::ranges::find(end.moved, toEntityId(id)) == end.moved.end())
                continue;
            const double d =
                (end.scene.globalPose(toEntityId(id)).position - target->position).head<2>().norm();
            text +=
                QLatin1Char('\n') +
                tr("%1 ended %2 m from its pinned placement.").arg(qs(e->name)).arg(d, 0, 'f', 3);
        }
    }
    resultText_ = text;
    stale_ = false;
    tabs_->setCurrentIndex(0);
    status_->setText(text);
    emit message(text, !solved);
    fillTimeline();
    enableResultControls();
    emit resultAvailable(true);
    setTime(duration());
    // Edits made while the worker ran: the result is already out of date.
    updateStale();
}

void PlanningPanel::fillTimeline() {
    timeline_->clear();
    std::vector<double> seconds;
    std::vector<IterationOutcome::Kind> outcomes;
    if (!result_) {
        chart_->setData({}, {});
        return;
    }
    for (const auto& it : result_->record.iterations) {
        auto* row = new QTreeWidgetItem(timeline_);
        row->setText(0, QString::number(it.index));
        QStringList plan;
        for (const auto& a : it.plan)
            plan << qs(a);
        const IterationOutcome outcome = iterationOutcome(it);
        row->setText(1, outcome.text);
        row->setForeground(1, outcomeColour(outcome.kind));
        row->setToolTip(1, plan.isEmpty() ? outcome.text
                                          : tr("%n step(s):", nullptr, int(plan.size())) +
                                                QLatin1Char('\n') + plan.join(QLatin1Char('\n')));
        row->setText(2, tr("%1 %2 s").arg(qs(it.solver)).arg(it.seconds, 0, 'f', 3));
        row->setText(3, it.failedAction.empty() ? tr("—") : qs(it.failedAction));
        row->setToolTip(3, qs(it.failure));
        QStringList learned;
        for (const auto& f : it.learned)
            learned << qs(f);
        row->setText(4, learned.join(QStringLiteral(" ")));
        row->setToolTip(4, learned.join(QLatin1Char('\n')));
        QStringList sampled;
        for (const auto& s : it.sampled)
            sampled << qs(s);
        row->setText(5, sampled.join(QStringLiteral(" ")));
        seconds.push_back(it.seconds);
        outcomes.push_back(outcome.kind);
    }
    chart_->setData(seconds, outcomes);
    for (int c = 0; c < timeline_->columnCount(); ++c)
        timeline_->resizeColumnToContents(c);
}

void PlanningPanel::showTimelineRow(int row) {
    selectedIteration_ = row;
    chart_->setHighlighted(row);
    if (result_ && row >= 0 && row < int(result_->record.iterations.size())) {
        const auto& it = result_->record.iterations[std::size_t(row)];
        status_->setText(tr("Iteration %1: %2").arg(it.index).arg(iterationOutcome(it).text));
    }
    if (viewport_) viewport_->refresh();
}

void PlanningPanel::play() {
    if (duration() <= 0) return;
    if (time_ >= duration() - 1e-6) setTime(0.0);
    playStart_ = time_;
    playClock_.start();
    playTimer_.start();
    playButton_->setText(tr("Pause"));
}

void PlanningPanel::pause() {
    playTimer_.stop();
    playButton_->setText(tr("Play"));
}

void PlanningPanel::tick() {
    const double speed = speed_->currentData().toDouble();
    const double t = playStart_ + speed * playClock_.elapsed() / 1000.0;
    if (t >= duration()) {
        setTime(duration());
        pause();
        return;
    }
    setTime(t);
}

void PlanningPanel::stepToNextAction() {
    pause();
    if (replay_)
        for (double s : replay_->actionStarts()) {
            if (s > time_ + 1e-6) {
                setTime(s);
                return;
            }
        }
    setTime(duration());
}

void PlanningPanel::setTime(double t) {
    time_ = std::clamp(t, 0.0, std::max(0.0, duration()));
    const QSignalBlocker block(slider_);
    slider_->setValue(duration() > 0 ? int(kSliderSteps * time_ / duration()) : 0);
    updateTimeLabel();
    if (viewport_) viewport_->refresh();
}

const tamp::ReplayState& PlanningPanel::frame() const {
    if (!frame_ || frame_->first != time_) frame_.emplace(time_, replay_->at(time_));
    return frame_->second;
}

void PlanningPanel::clearReplay() {
    replay_.reset();
    frame_.reset();
}

void PlanningPanel::updateTimeLabel() {
    QString action;
    if (replay_) {
        const int a = frame().action;
        if (a >= 0 && a < int(replay_->record().trajectories.size()))
            action =
                QStringLiteral("  ") + qs(replay_->record().trajectories[std::size_t(a)].action);
    }
    timeLabel_->setText(
        QStringLiteral("%1 / %2 s").arg(time_, 0, 'f', 1).arg(duration(), 0, 'f', 1));
    timeLabel_->setToolTip(action);
}

void PlanningPanel::options(WorldDrawOptions& o) const {
    if (stale_) return;
    if (!replay_) {
        const auto names = tamp::recordNames(doc_->scene());
        for (const auto& c : culprits_)
            if (const auto it = names.find(c); it != names.end())
                o.selected.insert(toId(it->second));
        return;
    }
    for (const world::EntityId id : frame().moved)
        o.hidden.insert(toId(id));
    o.hidden.insert(kRobotId);
}

void PlanningPanel::overlay(render::DrawData& out) {
    if (!replay_ || stale_) return;
    const tamp::ReplayState& f = frame();
    for (const world::EntityId id : f.moved)
        if (const auto* e = f.scene.find(id))
            render::addEntityAt(out, *e, f.scene.globalPose(id), 0, render::pickId(id));
    appendRobot(viewport_ ? viewport_->robotModel().get() : nullptr, f.q, 0, render::kNoPick, out);
    // Base path of the whole execution.
    render::addBasePath(out, tamp::recordBasePath(replay_->record()), {0.1f, 0.45f, 0.9f, 0.9f});
    // The selected iteration's learned facts as arrows between the items they name.
    if (result_ && selectedIteration_ >= 0 &&
        selectedIteration_ < int(result_->record.iterations.size())) {
        for (const auto& fact :
             result_->record.iterations[std::size_t(selectedIteration_)].learned) {
            auto atom = tamp::parseAtom(fact);
            if (!atom || atom->args.size() < 2) continue;
            const auto a = replay_->entityOf(atom->args[0]), b = replay_->entityOf(atom->args[1]);
            if (!a || !b) continue;
            render::Arrow arrow;
            arrow.from = before_.scene.worldAabb(*b).centre();
            arrow.to = before_.scene.worldAabb(*a).centre();
            arrow.label = atom->predicate;
            out.arrows.push_back(arrow);
        }
    }
}

bool PlanningPanel::applyResult() {
    if (!result_ || stale_ || result_->status != tamp::SolveStatus::Solved ||
        result_->record.executedPlan.empty() || !replay_)
        return false;
    // The recorded end state: every item the run moved gets its final pose and support.
    const tamp::ReplayState end = replay_->at(replay_->duration());
    world::WorldDocument after = doc_->snapshot();
    for (const world::EntityId id : end.moved) {
        const world::Entity* e = end.scene.find(id);
        if (!e || !after.scene.contains(id) ||
            (e->parent != world::kWorld && !after.scene.contains(e->parent)))
            continue;
        (void)after.scene.reparent(id, world::kWorld);
        (void)after.scene.setGlobalPose(id, end.scene.globalPose(id));
        (void)after.scene.reparent(id, e->parent, e->parentSurface);
    }
    if (end.q.size() >= 3) {
        after.robot.x = end.q[0];
        after.robot.y = end.q[1];
        after.robot.yaw = end.q[2];
    }
    doc_->undoStack()->push(new SnapshotCommand(doc_, tr("Apply plan result"), doc_->snapshot(),
                                                std::move(after), doc_->selection()));
    // The animation now starts from the applied state; keep showing the world itself.
    clearReplay();
    if (viewport_) viewport_->refresh();
    emit message(tr("Applied the plan's final poses (Undo restores the world before planning)."),
                 false);
    return true;
}

} // namespace ts::widgets
