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
#include <map>
#include <optional>
#include <utility>

#include "core/result.h"
#include "world/scene.h"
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

/// A goal's exact placement, pinned by clicking a point of the destination's surface: the
/// item's pose in the surface frame (origin at the centre of the top face, z up), upright
/// and resting on it. The goal atom stays (attached_to ITEM OWNER); the pin says where on
/// OWNER. Saved in the world file as a world::GoalPin on the goal's <goal> element.
struct PinnedPlacement {
    Id owner = 0;
    std::string surface;
    geometry::Pose surface_T_item; ///< turned by `yaw` about z, z = the item's resting offset
    double yaw = 0.0; ///< rad, the heading the file stores (exact, for a save/load fixed point)
    friend bool operator==(const PinnedPlacement&, const PinnedPlacement&) = default;
};

/// The placement a world::GoalPin denotes in `scene`; nullopt when its names do not exist.
[[nodiscard]] std::optional<std::pair<Id, PinnedPlacement>>
pinnedPlacementOf(const world::Scene& scene, const world::GoalPin& pin);
/// Pins by item id.
using Pins = std::map<Id, PinnedPlacement>;

/// The pins as world::GoalPin (entity names), skipping those whose item or owner is gone;
/// no other checks (world::pinnedPose, world::overlappingPins do those).
[[nodiscard]] std::vector<world::GoalPin> toGoalPins(const world::Scene& scene, const Pins& pins);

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
    void setGoals(const std::vector<std::string>& goals);
    /// Goals and pinned placements together (one undo step sets both).
    void setGoals(const std::vector<std::string>& goals, const Pins& pins);
    /// Pinned placements of goal items. They are part of the undo history with the goals,
    /// and are saved in the world file (world() itself carries none: snapshot() and the
    /// saved file add them as world::GoalPin).
    [[nodiscard]] const Pins& pins() const { return pins_; }
    /// The pins as the world file stores them: those valid in the current scene whose item
    /// and owner exist (world::pinnedPose). `problems` gets one sentence per pin left out
    /// (an edit since the click moved furniture onto it, or shrank its surface).
    [[nodiscard]] std::vector<world::GoalPin> goalPins(QStringList* problems = nullptr) const;
    /// World pose of a pinned item's placement, when the pin's owner and surface exist.
    [[nodiscard]] std::optional<geometry::Pose> pinnedWorldPose(Id item) const;
    void setPlannerSettings(const world::PlannerSettings& settings);
    /// A copy of the world with its pins (goalPins()), for planning and for structural
    /// commands that restore snapshots (restoreWorld keeps the current pins: they follow
    /// the goals' undo history).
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
    void selectionChanged();
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    void pruneSelection();
    world::WorldDocument world_;
    QUndoStack undo_;
    QString path_;
    QVector<Id> selection_;
    Pins pins_;
    bool forcedModified_ = false;
};

} // namespace ts::widgets
