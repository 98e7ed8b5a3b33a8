// SPDX-License-Identifier: Apache-2.0
#pragma once

// The open world: a world::WorldDocument, its file path, its undo stack and the selection.
// Every edit goes through a QUndoCommand (commands.h) that calls the mutators below; the
// mutators emit typed change signals the docks and the viewport listen to (Tiled style).

#include <QObject>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QUndoStack>
#include <QVector>
#include <optional>
#include <vector>

#include "core/result.h"
#include "world/goal.h"
#include "world/scene.h"
#include "world/world_document.h"
#include "world/world_file.h"

namespace ts::widgets {

/// Entity ids as Qt sees them (world::EntityId's underlying value). 0 is the world.
using Id = quint32;
/// The robot's start pose, selectable and movable like an entity.
inline constexpr Id kRobotId = 0xFFFFFFF0u;

[[nodiscard]] inline world::EntityId toEntityId(Id id) {
    return world::EntityId{id};
}
[[nodiscard]] inline Id toId(world::EntityId id) {
    return world::toIndex(id);
}

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    [[nodiscard]] const world::WorldDocument& world() const { return world_; }
    [[nodiscard]] const world::Scene& scene() const { return world_.scene; }
    [[nodiscard]] QUndoStack* undoStack() { return &undo_; }

    /// Absolute path of the file, empty for an untitled document.
    [[nodiscard]] QString filePath() const { return path_; }
    [[nodiscard]] QString displayName() const;
    /// Unsaved changes (an undo stack away from its clean index, or a recovered autosave).
    [[nodiscard]] bool isModified() const;

    /// Reads a world file. On failure returns the loader's message (file:line and entity)
    /// and leaves this document untouched.
    [[nodiscard]] core::Status load(const QString& path);
    /// Replaces the world (new from template, recovered autosave) and clears the history.
    void reset(world::WorldDocument world, const QString& path, bool modified = false);
    /// Atomic save to `path` (becomes the document's path); marks the stack clean.
    [[nodiscard]] core::Status save(const QString& path);
    /// Writes a copy (autosave) without touching the path or the clean state.
    [[nodiscard]] core::Status saveCopy(const QString& path) const;
    [[nodiscard]] std::string toXml() const;

    // Mutators for commands. Each emits the matching signal; none touches the undo stack.
    void restoreWorld(const world::WorldDocument& world);
    [[nodiscard]] core::Status setLocalPose(Id id, const geometry::Pose& local);
    [[nodiscard]] core::Status setRobotStart(const world::RobotStart& start);
    [[nodiscard]] core::Status rename(Id id, const QString& name);
    [[nodiscard]] core::Status reparent(Id id, Id parent, const std::string& surface);
    /// Replaces the entity's editable properties (shapes, colour, kind, flags, furniture
    /// parameters, surfaces, local pose); id, name and parent stay.
    [[nodiscard]] core::Status setProperties(Id id, const world::Entity& properties);
    /// Replaces the goals (world::Goal over entity ids, with their pins).
    void setGoals(const std::vector<world::Goal>& goals);
    /// The goals as they are planned and saved: a pin that is no longer valid in the current
    /// scene (an edit since the click moved furniture onto it, or shrank its surface) is
    /// left out, with one sentence in `problems`; the goal itself stays.
    [[nodiscard]] std::vector<world::Goal> plannableGoals(QStringList* problems = nullptr) const;
    /// World pose of a pinned item's placement, when the pin's owner and surface exist.
    [[nodiscard]] std::optional<geometry::Pose> pinnedWorldPose(Id item) const;
    /// The pin of `item`'s goal, if it has one.
    [[nodiscard]] const world::Goal* pinnedGoalOf(Id item) const;
    void setPlannerSettings(const world::PlannerSettings& settings);
    /// The robot description (File ▸ Robot; the world file's <robot urdf srdf side>).
    void setRobotDescription(const world::RobotDescription& description);
    /// A copy of the world with plannableGoals(), for planning, saving and for structural
    /// commands that restore snapshots.
    [[nodiscard]] world::WorldDocument snapshot() const;

    // Selection (not part of the undo history).
    [[nodiscard]] QVector<Id> selection() const { return selection_; }
    [[nodiscard]] bool isSelected(Id id) const { return selection_.contains(id); }
    void setSelection(const QVector<Id>& ids);
    void toggleSelected(Id id);

    /// A name not used in the scene: `stem` itself or stem_2, stem_3, ...
    [[nodiscard]] std::string uniqueName(const std::string& stem) const;

signals:
    void worldReset();       ///< everything may have changed (load, undo of a structure edit)
    void structureChanged(); ///< entities added/removed/renamed/reparented
    void entityChanged(quint32 id); ///< pose or properties of one entity (or kRobotId)
    void goalsChanged();
    void plannerSettingsChanged();
    void robotDescriptionChanged(); ///< also on worldReset (another world may name another)
    void selectionChanged();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    void pruneSelection();
    world::WorldDocument world_;
    QUndoStack undo_;
    QString path_;
    QVector<Id> selection_;
    bool forcedModified_ = false;
};

} // namespace ts::widgets
