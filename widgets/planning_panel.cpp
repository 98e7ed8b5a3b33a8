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
#include <QTreeWidget>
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

// ---- SolverChart ---------------------------------------------------------------------

SolverChart::SolverChart(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("solverChart"));
    setMinimumHeight(90);
}

void SolverChart::setData(const std::vector<double>& seconds, const std::vector<bool>& failed) {
    seconds_ = seconds;
    failed_ = failed;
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
        QColor c = (i < int(failed_.size()) && failed_[std::size_t(i)]) ? QColor(0xd9, 0x6b, 0x2b)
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
    buttons->addWidget(planButton_);
    buttons->addWidget(cancelButton_);
    buttons->addStretch(1);
    buttons->addWidget(applyButton_);
    v->addLayout(buttons);
    status_ = new QLabel(tr("Set goals, then press Plan."));
    status_->setObjectName(QStringLiteral("planStatus"));
    status_->setWordWrap(true);
    v->addWidget(status_);
    budget_ = new QProgressBar;
    budget_->setRange(0, 1000);
    budget_->setValue(0);
    budget_->setFormat(tr("elapsed"));
    v->addWidget(budget_);

    // The animation controls sit under the status, so they stay visible however small the
    // dock is; below them the live plan and facts, then the timeline beside its chart.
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

    auto* split = new QSplitter(Qt::Vertical);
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
    split->addWidget(live);

    timeline_ = new QTreeWidget;
    timeline_->setObjectName(QStringLiteral("timeline"));
    timeline_->setRootIsDecorated(false);
    timeline_->setColumnCount(6);
    timeline_->setHeaderLabels(
        {tr("#"), tr("Plan"), tr("Solver"), tr("Failed action"), tr("Learned"), tr("Sampled")});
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
    split->addWidget(history);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    // The panes share the height by their stretch, not by the lists' tall size hints.
    for (QWidget* w : {static_cast<QWidget*>(plan_), static_cast<QWidget*>(facts_),
                       static_cast<QWidget*>(timeline_), static_cast<QWidget*>(chart_)}) {
        w->setMinimumHeight(40);
        w->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Ignored);
    }
    v->addWidget(split, 1);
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
    // A different world invalidates the result shown.
    connect(doc_, &Document::worldReset, this, [this] {
        if (controller_.running()) return;
        if (result_ && !doc_->undoStack()->count()) {
            result_.reset();
            record_.reset();
            clearReplay();
            timeline_->clear();
            chart_->setData({}, {});
            applyButton_->setEnabled(false);
            emit resultAvailable(false);
            if (viewport_) viewport_->refresh();
        }
    });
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
    livePlan_.clear();
    liveAction_ = -1;
    culprits_.clear();
    plan_->clear();
    facts_->clear();
    if (!controller_.start(before_, name, &why)) {
        status_->setText(tr("Cannot plan: %1").arg(why));
        emit message(tr("Cannot plan: %1").arg(why), true);
        return false;
    }
    pause();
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
    QString text;
    switch (result_->status) {
    case tamp::SolveStatus::Solved:
        text = tr("Solved in %1 s: %n action(s), %2 iteration(s).", nullptr,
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
    default: text = tr("Failed: %1").arg(qs(result_->message)); break;
    }
    // The loop plans (attached_to ITEM OWNER); say how far each pinned item ended from its pin.
    if (solved && replay_) {
        const tamp::ReplayState end = replay_->at(replay_->duration());
        for (const auto& [id, pin] : doc_->pins()) {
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
    status_->setText(text);
    emit message(text, !solved);
    fillTimeline();
    const bool animatable = duration() > 0;
    for (QWidget* w : {static_cast<QWidget*>(playButton_), static_cast<QWidget*>(stepButton_),
                       static_cast<QWidget*>(slider_)})
        w->setEnabled(animatable);
    applyButton_->setEnabled(solved);
    emit resultAvailable(true);
    setTime(duration());
}

void PlanningPanel::fillTimeline() {
    timeline_->clear();
    std::vector<double> seconds;
    std::vector<bool> failed;
    if (!result_) return;
    for (const auto& it : result_->record.iterations) {
        auto* row = new QTreeWidgetItem(timeline_);
        row->setText(0, QString::number(it.index));
        QStringList plan;
        for (const auto& a : it.plan)
            plan << qs(a);
        row->setText(1,
                     it.plan.empty()
                         ? tr("(no plan: %1)").arg(QString::fromUtf8(tamp::toString(it.planStatus)))
                         : tr("%n step(s)", nullptr, int(it.plan.size())));
        row->setToolTip(1, plan.join(QLatin1Char('\n')));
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
        failed.push_back(!it.failedAction.empty() || it.plan.empty());
    }
    chart_->setData(seconds, failed);
    for (int c = 0; c < timeline_->columnCount(); ++c)
        timeline_->resizeColumnToContents(c);
}

void PlanningPanel::showTimelineRow(int row) {
    selectedIteration_ = row;
    chart_->setHighlighted(row);
    if (result_ && row >= 0 && row < int(result_->record.iterations.size())) {
        const auto& it = result_->record.iterations[std::size_t(row)];
        status_->setText(tr("Iteration %1: %2")
                             .arg(it.index)
                             .arg(it.failure.empty() ? tr("plan ran through") : qs(it.failure)));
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
            action = QStringLiteral("  ") + qs(replay_->record().trajectories[std::size_t(a)].action);
    }
    timeLabel_->setText(
        QStringLiteral("%1 / %2 s").arg(time_, 0, 'f', 1).arg(duration(), 0, 'f', 1));
    timeLabel_->setToolTip(action);
}

void PlanningPanel::options(WorldDrawOptions& o) const {
    if (!replay_) {
        const auto names = tamp::recordNames(doc_->scene());
        for (const auto& c : culprits_)
            if (const auto it = names.find(c); it != names.end()) o.selected.insert(toId(it->second));
        return;
    }
    for (const world::EntityId id : frame().moved)
        o.hidden.insert(toId(id));
    o.hidden.insert(kRobotId);
}

void PlanningPanel::overlay(render::DrawData& out) {
    if (!replay_) return;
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
    if (!result_ || result_->status != tamp::SolveStatus::Solved || !replay_) return false;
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
