// SPDX-License-Identifier: Apache-2.0
#include "goals_panel.h"

#include <QGridLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "commands.h"
#include "world/support.h"
#include "world/goal.h"

namespace ts::widgets {

namespace {
QString qs(const std::string& s) {
    return QString::fromStdString(s);
}
} // namespace

QString goalSentence(const world::Goal& goal, const world::Scene& scene) {
    auto name = [&](std::size_t i) {
        const world::Entity* e = scene.find(goal.args[i]);
        return e ? qs(e->name) : qs(world::argName(goal.args[i], scene));
    };
    QString s;
    if (goal.isPlacement() && goal.owner() == world::kRobotArg)
        s = QObject::tr("the robot holds %1").arg(name(0));
    else if (goal.isPlacement())
        s = QObject::tr("%1 rests on %2").arg(name(0), name(1));
    else
        return qs(world::goalText(goal, scene));
    if (goal.pin)
        s += QObject::tr(", pinned at (%1, %2), turned %3°, on %4")
                 .arg(goal.pin->x, 0, 'f', 3)
                 .arg(goal.pin->y, 0, 'f', 3)
                 .arg(goal.pin->yaw * 180.0 / 3.14159265358979323846, 0, 'f', 0)
                 .arg(qs(goal.pin->surface));
    return s;
}

QString goalRefusal(const world::Scene& scene, Id item, Id owner) {
    const auto* e = scene.find(toEntityId(item));
    const auto* o = scene.find(toEntityId(owner));
    if (e == nullptr || o == nullptr) return QObject::tr("That entity no longer exists.");
    if (e->kind == world::EntityKind::Furniture || e->furniture != world::FurnitureType::None)
        return QObject::tr("%1 is furniture: the robot does not move furniture.").arg(qs(e->name));
    if (!e->graspable) return QObject::tr("%1 is not graspable.").arg(qs(e->name));
    if (item == owner) return QObject::tr("%1 cannot rest on itself.").arg(qs(e->name));
    if (o->surfaces.empty())
        return QObject::tr("%1 has no support surface to put things on.").arg(qs(o->name));
    if (scene.isAncestor(e->id, o->id))
        return QObject::tr("%1 rests on %2: it cannot go onto it.").arg(qs(o->name), qs(e->name));
    // The item's footprint must fit on at least one surface of the destination.
    const world::Footprint fp = world::footprintOf(*e);
    const double needX = fp.radius > 0 ? 2 * fp.radius : std::min(fp.sizeX, fp.sizeY);
    const double needY = fp.radius > 0 ? 2 * fp.radius : std::max(fp.sizeX, fp.sizeY);
    for (const auto& s : o->surfaces) {
        const double lo = std::min(s.sizeX, s.sizeY), hi = std::max(s.sizeX, s.sizeY);
        const bool fitsPlan = needX <= lo && needY <= hi;
        const bool fitsHeight = s.clearance <= 0 || fp.height <= s.clearance;
        if (fitsPlan && fitsHeight) return {};
    }
    return QObject::tr("%1 is too small for %2 (%3 × %4 × %5 m).")
        .arg(qs(o->name), qs(e->name))
        .arg(fp.radius > 0 ? 2 * fp.radius : fp.sizeX, 0, 'f', 3)
        .arg(fp.radius > 0 ? 2 * fp.radius : fp.sizeY, 0, 'f', 3)
        .arg(fp.height, 0, 'f', 3);
}

std::optional<world::GoalPin> pinAt(const world::Scene& scene, Id item, Id owner,
                                     const Eigen::Vector3d& world_point, QString* why) {
    const auto* e = scene.find(toEntityId(item));
    const auto* o = scene.find(toEntityId(owner));
    if (e == nullptr || o == nullptr) {
        if (why) *why = QObject::tr("That entity no longer exists.");
        return std::nullopt;
    }
    const world::Footprint fp = world::footprintOf(*e);
    const geometry::Pose world_T_item = scene.globalPose(e->id);
    bool onSurface = false;
    for (const auto& s : o->surfaces) {
        const auto sp = scene.surfacePose(o->id, s.name);
        if (!sp) continue;
        const Eigen::Vector3d local = sp->inverse() * world_point;
        if (std::abs(local.z()) > 0.03 || std::abs(local.x()) > s.sizeX / 2 + 1e-6 ||
            std::abs(local.y()) > s.sizeY / 2 + 1e-6)
            continue;
        onSurface = true;
        // Same heading as now, expressed in the surface frame; upright on the top face.
        const double yaw =
            geometry::Pose(Eigen::Vector3d::Zero(),
                           (sp->orientation.conjugate() * world_T_item.orientation).normalized())
                .yaw();
        const world::GoalPin pin{s.name, local.x(), local.y(), yaw};
        // The footprint's corners (or circle) must stay on the surface.
        const double c = std::abs(std::cos(yaw)), sn = std::abs(std::sin(yaw));
        const double halfX = fp.radius > 0 ? fp.radius : 0.5 * (c * fp.sizeX + sn * fp.sizeY);
        const double halfY = fp.radius > 0 ? fp.radius : 0.5 * (sn * fp.sizeX + c * fp.sizeY);
        if (std::abs(local.x()) + halfX > s.sizeX / 2 + 1e-6 ||
            std::abs(local.y()) + halfY > s.sizeY / 2 + 1e-6) {
            if (why)
                *why = QObject::tr("%1 would overhang the edge of %2 (%3) there.")
                           .arg(qs(e->name), qs(o->name), qs(s.name));
            continue;
        }
        if (s.clearance > 0 && fp.height > s.clearance) {
            if (why)
                *why = QObject::tr("%1 is taller than the space above %2 (%3).")
                           .arg(qs(e->name), qs(o->name), qs(s.name));
            continue;
        }
        // Nothing the robot cannot move may stand there (the file's rule: world::pinnedPose).
        if (auto pose = world::pinnedPose(scene, e->id, o->id, pin); !pose) {
            if (why) *why = QString::fromStdString(pose.error().message);
            continue;
        }
        if (why) why->clear();
        return pin;
    }
    if (!onSurface && why)
        *why = QObject::tr("Click a point on the top of %1 to pin the placement.").arg(qs(o->name));
    return std::nullopt;
}

GoalsPanel::GoalsPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    setObjectName(QStringLiteral("goalsPanel"));
    auto* v = new QVBoxLayout(this);
    // Tight margins: the dock is short at 1024x700 and every button must stay visible.
    v->setContentsMargins(6, 6, 6, 6);
    v->setSpacing(4);
    mode_ = new QPushButton(tr("Set goal…"));
    mode_->setObjectName(QStringLiteral("setGoalButton"));
    mode_->setCheckable(true);
    mode_->setToolTip(tr("Click an item (Ctrl-click for several), then a table or shelf board"));
    connect(mode_, &QPushButton::toggled, this, [this](bool on) {
        if (!on) cancelPending();
        emit setGoalModeRequested(on);
    });
    v->addWidget(mode_);
    pin_ = new QPushButton(tr("Pin exact placement"));
    pin_->setObjectName(QStringLiteral("pinPlacementButton"));
    pin_->setCheckable(true);
    pin_->setToolTip(tr("In set-goal mode, the destination click pins the item at the point "
                        "clicked (shown as a ghost) instead of anywhere on the surface"));
    connect(pin_, &QPushButton::toggled, this, [this] { rebuild(); });
    v->addWidget(pin_);
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    // Not height-for-width: the dock's scroll area would size the panel to its preferred
    // height and push the buttons below the visible part of a short dock.
    {
        QSizePolicy policy(QSizePolicy::Preferred, QSizePolicy::Minimum);
        policy.setHeightForWidth(false);
        hint_->setSizePolicy(policy);
        hint_->setMinimumHeight(hint_->fontMetrics().lineSpacing() + 2);
    }
    v->addWidget(hint_);
    list_ = new QTreeWidget;
    list_->setObjectName(QStringLiteral("goalsList"));
    list_->setColumnCount(2);
    list_->setHeaderLabels({tr("Goal"), tr("PDDL")});
    list_->setRootIsDecorated(false);
    // The sentence gets the width and wraps; the PDDL column keeps a readable width.
    list_->setWordWrap(true);
    list_->setTextElideMode(Qt::ElideNone);
    list_->header()->setStretchLastSection(false);
    list_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    list_->header()->setSectionResizeMode(1, QHeaderView::Interactive);
    list_->header()->resizeSection(1, 110);
    list_->header()->setMinimumSectionSize(60);
    // Every row says all of itself in a tooltip, however narrow the dock.
    connect(list_->model(), &QAbstractItemModel::dataChanged, this,
            [this](const QModelIndex& from, const QModelIndex& to) {
                for (int r = from.row(); r <= to.row(); ++r) {
                    QTreeWidgetItem* item = list_->topLevelItem(r);
                    if (item == nullptr) continue;
                    const QString tip = item->text(1).isEmpty()
                                            ? item->text(0)
                                            : item->text(0) + QLatin1Char('\n') + item->text(1);
                    for (int c = 0; c < 2; ++c)
                        if (item->toolTip(c) != tip) item->setToolTip(c, tip);
                }
            });
    connect(list_, &QTreeWidget::itemDoubleClicked, this, [this] { editCurrent(); });
    // A few rows stay visible however short the dock; the list takes what is left.
    list_->setMinimumHeight(2 * list_->fontMetrics().lineSpacing() + list_->header()->sizeHint().height() + 6);
    v->addWidget(list_, 1);
    // Two rows of two, so no button is clipped at the dock's default width.
    auto* row = new QGridLayout;
    row->setVerticalSpacing(2);
    int buttons = 0;
    auto button = [&](const QString& text, const char* name, auto fn) {
        auto* b = new QPushButton(text);
        b->setObjectName(QString::fromLatin1(name));
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        b->setMinimumWidth(b->fontMetrics().horizontalAdvance(text) + 24);
        connect(b, &QPushButton::clicked, this, fn);
        row->addWidget(b, buttons / 2, buttons % 2);
        ++buttons;
    };
    button(tr("Edit"), "goalEdit", [this] { editCurrent(); });
    button(tr("Up"), "goalUp", [this] { moveCurrent(-1); });
    button(tr("Down"), "goalDown", [this] { moveCurrent(+1); });
    button(tr("Delete"), "goalDelete", [this] { deleteCurrent(); });
    v->addLayout(row);
    connect(doc_, &Document::goalsChanged, this, &GoalsPanel::rebuild);
    connect(doc_, &Document::worldReset, this, [this] {
        pending_.clear();
        rebuild();
    });
    rebuild();
}

void GoalsPanel::rebuild() {
    const int current = list_->indexOfTopLevelItem(list_->currentItem());
    list_->clear();
    for (const auto& g : doc_->world().goals) {
        auto* item = new QTreeWidgetItem(list_);
        item->setText(0, goalSentence(g, doc_->scene()));
        item->setText(1, qs(world::goalText(g, doc_->scene())));
    }
    if (current >= 0 && current < list_->topLevelItemCount())
        list_->setCurrentItem(list_->topLevelItem(current));
    QString pending;
    for (Id id : pending_)
        if (const auto* e = doc_->scene().find(toEntityId(id)))
            pending += (pending.isEmpty() ? "" : ", ") + qs(e->name);
    hint_->setText(!mode_->isChecked() ? tr("%n goal(s).", nullptr, int(doc_->world().goals.size()))
                   : pending.isEmpty() ? tr("Click the item(s) to move.")
                   : pin_->isChecked()
                       ? tr("Now click the exact point where %1 should stand.").arg(pending)
                       : tr("Now click where %1 should go.").arg(pending));
    hint_->setToolTip(hint_->text()); // all of it, however short the dock
}

void GoalsPanel::refuse(const QString& reason) {
    lastRefusal_ = reason;
    emit refused(reason);
}

void GoalsPanel::cancelPending() {
    pending_.clear();
    rebuild();
}

bool GoalsPanel::pinMode() const {
    return pin_->isChecked();
}

void GoalsPanel::setPinMode(bool on) {
    pin_->setChecked(on);
}

void GoalsPanel::handleClick(quint32 id, Qt::KeyboardModifiers mods,
                             const std::optional<Eigen::Vector3d>& point) {
    lastRefusal_.clear();
    if (!mode_->isChecked()) {
        const QSignalBlocker block(mode_);
        mode_->setChecked(true);
    }
    const world::Scene& scene = doc_->scene();
    const auto* e = scene.find(toEntityId(id));
    if (e == nullptr) {
        if (!pending_.isEmpty()) refuse(tr("Click a table or a shelf board as the destination."));
        return;
    }
    const bool additive = mods & (Qt::ControlModifier | Qt::ShiftModifier);
    const bool isItem = e->kind == world::EntityKind::Item;
    // A click on something with surfaces while items wait is a destination, unless the user
    // is adding to the item set.
    if (!pending_.isEmpty() && !e->surfaces.empty() && !(additive && isItem) &&
        !pending_.contains(id)) {
        std::vector<world::Goal> goals = doc_->world().goals;
        QStringList added;
        for (Id item : pending_) {
            const QString why = goalRefusal(scene, item, id);
            if (!why.isEmpty()) {
                refuse(why);
                return;
            }
        }
        std::optional<world::GoalPin> pin;
        if (pin_->isChecked()) {
            if (pending_.size() != 1) {
                refuse(tr("Pin one item at a time: one point is one placement."));
                return;
            }
            if (!point) {
                refuse(tr("Click a point on the surface to pin the placement."));
                return;
            }
            QString why;
            pin = pinAt(scene, pending_.front(), id, *point, &why);
            if (!pin) {
                refuse(why);
                return;
            }
        }
        for (Id item : pending_) {
            // A new goal for an item replaces its old placement goal (and its pin).
            std::erase_if(goals, [&](const world::Goal& g) {
                return g.isPlacement() && g.item() == toEntityId(item);
            });
            world::Goal goal = world::placementGoal(toEntityId(item), e->id);
            goal.pin = pin;
            added << qs(world::goalText(goal, scene));
            goals.push_back(std::move(goal));
        }
        if (pin)
            if (auto clash = world::overlappingPins(scene, goals)) {
                refuse(qs(*clash));
                return;
            }
        doc_->undoStack()->push(
            new GoalsCommand(doc_, std::move(goals), tr("Goal: %1").arg(added.join(QLatin1Char(' ')))));
        pending_.clear();
        emit status(tr("Added %1").arg(added.join(QStringLiteral(", "))));
        rebuild();
        return;
    }
    if (!isItem) {
        refuse(
            e->furniture != world::FurnitureType::None || e->kind == world::EntityKind::Furniture
                ? tr("%1 is furniture: click an item first, then the furniture.").arg(qs(e->name))
                : tr("%1 cannot be moved by the robot.").arg(qs(e->name)));
        return;
    }
    if (!e->graspable) {
        refuse(tr("%1 is not graspable.").arg(qs(e->name)));
        return;
    }
    if (additive) {
        if (pending_.contains(id))
            pending_.removeAll(id);
        else
            pending_.push_back(id);
    } else {
        pending_ = {id};
    }
    doc_->setSelection(pending_);
    rebuild();
}

void GoalsPanel::editCurrent() {
    const int row = list_->indexOfTopLevelItem(list_->currentItem());
    std::vector<world::Goal> goals = doc_->world().goals;
    if (row < 0 || row >= int(goals.size())) return;
    world::Goal& goal = goals[std::size_t(row)];
    const QString before = qs(world::goalText(goal, doc_->scene()));
    bool ok = false;
    const QString text = QInputDialog::getText(this, tr("Edit goal"), tr("PDDL atom:"),
                                               QLineEdit::Normal, before, &ok)
                             .trimmed();
    if (!ok || text.isEmpty() || text == before) return;
    // The one goal parser: names must be entities, the same rules as the world file's.
    auto parsed = world::parseGoal(text.toStdString(), doc_->scene());
    if (!parsed) {
        refuse(qs(parsed.error().message));
        return;
    }
    // The pin stays with the same placement goal only.
    if (parsed->predicate == goal.predicate && parsed->args == goal.args) parsed->pin = goal.pin;
    goal = std::move(*parsed);
    doc_->undoStack()->push(new GoalsCommand(doc_, std::move(goals), tr("Edit goal")));
}

void GoalsPanel::moveCurrent(int delta) {
    const int row = list_->indexOfTopLevelItem(list_->currentItem());
    std::vector<world::Goal> goals = doc_->world().goals;
    const int to = row + delta;
    if (row < 0 || to < 0 || to >= int(goals.size())) return;
    std::swap(goals[std::size_t(row)], goals[std::size_t(to)]);
    doc_->undoStack()->push(new GoalsCommand(doc_, std::move(goals), tr("Reorder goals")));
    list_->setCurrentItem(list_->topLevelItem(to));
}

void GoalsPanel::deleteCurrent() {
    const int row = list_->indexOfTopLevelItem(list_->currentItem());
    std::vector<world::Goal> goals = doc_->world().goals;
    if (row < 0 || row >= int(goals.size())) return;
    goals.erase(goals.begin() + row);
    doc_->undoStack()->push(new GoalsCommand(doc_, std::move(goals), tr("Delete goal")));
}

} // namespace ts::widgets
