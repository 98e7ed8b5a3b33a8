// SPDX-License-Identifier: Apache-2.0
#pragma once

// The goals dock: the world's goal atoms as readable sentences and PDDL, with edit, reorder
// and delete (all undoable), and the click-to-goal flow the viewport's set-goal mode feeds:
// click one or more items (Ctrl/Shift adds), then a table or shelf board to add
// (attached_to ITEM OWNER) for each. Invalid goals are refused at once with the reason.

#include <optional>

#include <Eigen/Core>
#include <QStringList>
#include <QVector>
#include <QWidget>

#include "document.h"

class QLabel;
class QPushButton;
class QTreeWidget;

namespace ts::widgets {

/// "cube1 rests on table-2" for (attached_to cube1 table-2), with its pin; the atom otherwise.
[[nodiscard]] QString goalSentence(const world::Goal& goal, const world::Scene& scene);

/// Why `item` cannot be put on `owner`, or empty when the goal is acceptable.
[[nodiscard]] QString goalRefusal(const world::Scene& scene, Id item, Id owner);

/// The placement of `item` resting on `owner` at the clicked world point (on the top face of
/// one of owner's surfaces), keeping the item's heading; nullopt with the reason in `why`
/// when the point is on no surface of owner or the item would overhang its edge there.
[[nodiscard]] std::optional<world::GoalPin> pinAt(const world::Scene& scene, Id item, Id owner,
                                                 const Eigen::Vector3d& world_point,
                                                 QString* why);

class GoalsPanel : public QWidget {
    Q_OBJECT
public:
    explicit GoalsPanel(Document* doc, QWidget* parent = nullptr);

    /// Items picked so far in set-goal mode (waiting for a destination).
    [[nodiscard]] QVector<Id> pendingItems() const { return pending_; }
    [[nodiscard]] bool pinMode() const;
    /// The last refusal shown (for tests), empty when the last click was accepted.
    [[nodiscard]] QString lastRefusal() const { return lastRefusal_; }

public slots:
    /// A click in set-goal mode on entity `id` (0: floor/background) at a world point. With
    /// "pin placement" on, a destination click pins the item at the point clicked.
    void handleClick(quint32 id, Qt::KeyboardModifiers mods,
                     const std::optional<Eigen::Vector3d>& point = std::nullopt);
    void setPinMode(bool on);
    void cancelPending();

signals:
    void setGoalModeRequested(bool on);
    void refused(const QString& reason);
    void status(const QString& text);

private:
    void rebuild();
    void editCurrent();
    void moveCurrent(int delta);
    void deleteCurrent();
    void refuse(const QString& reason);

    Document* doc_;
    QTreeWidget* list_ = nullptr;
    QLabel* hint_ = nullptr;
    QPushButton* mode_ = nullptr;
    QPushButton* pin_ = nullptr;
    QVector<Id> pending_;
    QString lastRefusal_;
};

} // namespace ts::widgets
