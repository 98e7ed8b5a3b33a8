// SPDX-License-Identifier: Apache-2.0
#pragma once

// Undo commands. Light edits (move, rename, reparent, properties, goals, settings) refer to
// entities by id and store before/after values. Structural edits (add, delete, duplicate,
// paste, apply a plan's result) store world snapshots: a Scene copy keeps its ids and its
// next-id counter, so restoring one keeps every later id-based command valid.
//
// A command whose first redo() fails marks itself obsolete; push() then drops it and
// Document users see the failure through lastError().

#include <QString>
#include <QUndoCommand>
#include <QVector>
#include <vector>

#include "document.h"

namespace ts::widgets {

enum CommandId : int {
    kMoveCommandId = 1001,
    kPropertiesCommandId = 1002,
    kRobotStartCommandId = 1003,
};

/// Replaces the whole world with `after` (redo) or `before` (undo).
class SnapshotCommand : public QUndoCommand {
public:
    SnapshotCommand(Document* doc, const QString& text, world::WorldDocument before,
                    world::WorldDocument after, QVector<Id> selectAfter = {});
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    world::WorldDocument before_, after_;
    QVector<Id> selectBefore_, selectAfter_;
};

/// Moves one or more entities to new local poses. Successive commands with the same
/// `dragSerial` (one mouse drag, one nudge burst) merge into one undo step.
class MoveCommand : public QUndoCommand {
public:
    struct Change {
        Id id = 0;
        geometry::Pose before, after;
    };
    MoveCommand(Document* doc, std::vector<Change> changes, int dragSerial,
                const QString& text = {});
    void undo() override;
    void redo() override;
    [[nodiscard]] int id() const override { return kMoveCommandId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* doc_;
    std::vector<Change> changes_;
    int serial_;
};

class RenameCommand : public QUndoCommand {
public:
    RenameCommand(Document* doc, Id id, const QString& newName);
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    Id id_;
    QString before_, after_;
};

/// Changes the reference (parent) keeping the world pose; undo restores the exact old
/// parent, surface and local pose.
class ReparentCommand : public QUndoCommand {
public:
    ReparentCommand(Document* doc, Id id, Id newParent, std::string surface);
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    Id id_;
    Id oldParent_ = 0, newParent_;
    std::string oldSurface_, newSurface_;
    geometry::Pose oldLocal_;
};

/// Replaces an entity's editable properties. Edits with the same `mergeKey` on the same
/// entity in a row (typing into a spin box) merge; an empty key never merges.
class PropertiesCommand : public QUndoCommand {
public:
    PropertiesCommand(Document* doc, Id id, world::Entity after, const QString& text,
                      const QString& mergeKey = {});
    void undo() override;
    void redo() override;
    [[nodiscard]] int id() const override { return kPropertiesCommandId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* doc_;
    Id id_;
    world::Entity before_, after_;
    QString key_;
};

/// Moves a parent-less item onto a support surface (and back on undo): used by the
/// gizmo's snapping and by "place on" drops. Keeps nothing of the old pose but restores it.
class PlaceOnSurfaceCommand : public QUndoCommand {
public:
    PlaceOnSurfaceCommand(Document* doc, Id id, Id owner, std::string surface,
                          const geometry::Pose& surface_T_item, const QString& text = {});
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    Id id_, owner_;
    std::string surface_;
    geometry::Pose local_;
    Id oldParent_ = 0;
    std::string oldSurface_;
    geometry::Pose oldLocal_;
};

class RobotStartCommand : public QUndoCommand {
public:
    RobotStartCommand(Document* doc, world::RobotStart after, int dragSerial = -1);
    void undo() override;
    void redo() override;
    [[nodiscard]] int id() const override { return kRobotStartCommandId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* doc_;
    world::RobotStart before_, after_;
    int serial_;
};

/// Replaces the goals (with their pins) in one undo step.
class GoalsCommand : public QUndoCommand {
public:
    GoalsCommand(Document* doc, std::vector<world::Goal> after, const QString& text);
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    std::vector<world::Goal> before_, after_;
};

class PlannerSettingsCommand : public QUndoCommand {
public:
    PlannerSettingsCommand(Document* doc, world::PlannerSettings after);
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    world::PlannerSettings before_, after_;
};

/// Changes the robot description (File ▸ Robot) in one undo step.
class RobotDescriptionCommand : public QUndoCommand {
public:
    RobotDescriptionCommand(Document* doc, world::RobotDescription after);
    void undo() override;
    void redo() override;

private:
    Document* doc_;
    world::RobotDescription before_, after_;
};

// Helpers building structural commands from the current document. They return nullptr
// (and set `error`) when the edit is invalid.

/// Adds the entities (in order; parents must come before children, referring to each other
/// by name) and selects the first. Names are made unique.
[[nodiscard]] QUndoCommand* makeAddCommand(Document* doc, std::vector<world::Entity> entities,
                                           const QString& text, QString* error);
/// Deletes the entities and their descendants; goals naming them are dropped in the same
/// step, and the command's text says so ("Delete cube1 and its goal").
[[nodiscard]] QUndoCommand* makeDeleteCommand(Document* doc, const QVector<Id>& ids,
                                              QString* error);
/// Copies the entities with their descendants (a clipboard payload, parents first).
[[nodiscard]] std::vector<world::Entity> copyEntities(const Document& doc, const QVector<Id>& ids);
/// Adds copies (new unique names, shifted by `offset` in their parent frame).
[[nodiscard]] QUndoCommand* makePasteCommand(Document* doc, std::vector<world::Entity> entities,
                                             const Eigen::Vector3d& offset, const QString& text,
                                             QString* error);

} // namespace ts::widgets
