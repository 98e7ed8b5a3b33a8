// SPDX-License-Identifier: Apache-2.0
#include "document.h"

#include <QFileInfo>

#include "world/furniture.h"
#include "world/support.h"

namespace ts::widgets {

std::optional<std::pair<Id, PinnedPlacement>> pinnedPlacementOf(const world::Scene& scene,
                                                                const world::GoalPin& pin) {
    const world::Entity* item = scene.find(pin.item);
    const world::Entity* owner = scene.find(pin.owner);
    if (item == nullptr || owner == nullptr) return std::nullopt;
    PinnedPlacement p;
    p.owner = toId(owner->id);
    p.surface = pin.surface;
    p.yaw = pin.yaw;
    p.surface_T_item =
        geometry::Pose::fromXyzYaw(pin.x, pin.y, world::restingOffset(*item), pin.yaw);
    return std::pair{toId(item->id), p};
}

Document::Document(QObject* parent) : QObject(parent) {
    connect(&undo_, &QUndoStack::cleanChanged, this,
            [this](bool) { emit modifiedChanged(isModified()); });
}

Document::~Document() {
    // ~QUndoStack clears the stack and emits indexChanged/cleanChanged; by then the members
    // declared after undo_ (path, selection) are gone, so nobody may hear those signals.
    // (destroyed() stays connected: an undo view still showing the stack needs it.)
    disconnect(&undo_, &QUndoStack::indexChanged, nullptr, nullptr);
    disconnect(&undo_, &QUndoStack::cleanChanged, nullptr, nullptr);
    disconnect(&undo_, &QUndoStack::canUndoChanged, nullptr, nullptr);
    disconnect(&undo_, &QUndoStack::canRedoChanged, nullptr, nullptr);
    disconnect(&undo_, &QUndoStack::undoTextChanged, nullptr, nullptr);
    disconnect(&undo_, &QUndoStack::redoTextChanged, nullptr, nullptr);
}

QString Document::displayName() const {
    return path_.isEmpty() ? tr("Untitled") : QFileInfo(path_).fileName();
}

bool Document::isModified() const {
    return forcedModified_ || !undo_.isClean();
}

core::Status Document::load(const QString& path) {
    auto loaded = world::loadWorld(path.toStdString());
    if (!loaded) return core::fail(loaded.error());
    reset(std::move(*loaded), QFileInfo(path).absoluteFilePath());
    return {};
}

void Document::reset(world::WorldDocument world, const QString& path, bool modified) {
    world_ = std::move(world);
    undo_.clear();
    undo_.setClean();
    selection_.clear();
    pins_.clear();
    for (const auto& pin : world_.pins)
        if (auto p = pinnedPlacementOf(world_.scene, pin)) pins_[p->first] = p->second;
    world_.pins.clear();
    forcedModified_ = modified;
    if (path_ != path) {
        path_ = path;
        emit filePathChanged(path_);
    }
    emit worldReset();
    emit goalsChanged();
    emit plannerSettingsChanged();
    emit selectionChanged();
    emit modifiedChanged(isModified());
}

core::Status Document::save(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    if (auto st = world::saveWorld(snapshot(), abs.toStdString()); !st) return st;
    undo_.setClean();
    forcedModified_ = false;
    if (path_ != abs) {
        path_ = abs;
        emit filePathChanged(path_);
    }
    emit modifiedChanged(false);
    return {};
}

core::Status Document::saveCopy(const QString& path) const {
    return world::saveWorld(snapshot(), path.toStdString());
}

std::string Document::toXml() const {
    return world::saveWorldToString(snapshot());
}

world::WorldDocument Document::snapshot() const {
    world::WorldDocument copy = world_;
    copy.warnings.clear();
    copy.pins = goalPins();
    return copy;
}

std::vector<world::GoalPin> toGoalPins(const world::Scene& scene, const Pins& pins) {
    std::vector<world::GoalPin> out;
    for (const auto& [id, pin] : pins) {
        const world::Entity* item = scene.find(toEntityId(id));
        const world::Entity* owner = scene.find(toEntityId(pin.owner));
        if (item == nullptr || owner == nullptr) continue; // deleted; undo brings it back
        out.push_back({item->name, owner->name, pin.surface, pin.surface_T_item.position.x(),
                       pin.surface_T_item.position.y(), pin.yaw});
    }
    return out;
}

std::vector<world::GoalPin> Document::goalPins(QStringList* problems) const {
    std::vector<world::GoalPin> out;
    for (auto& g : toGoalPins(world_.scene, pins_)) {
        std::string why;
        if (auto pose = world::pinnedPose(world_.scene, g); !pose) {
            why = pose.error().message;
        } else {
            out.push_back(g);
            if (auto clash = world::overlappingPins(world_.scene, out)) {
                out.pop_back();
                why = *clash;
            }
        }
        if (why.empty()) continue;
        if (problems)
            problems->push_back(tr("The pinned placement of %1 on %2: %3")
                                    .arg(QString::fromStdString(g.item),
                                         QString::fromStdString(g.owner),
                                         QString::fromStdString(why)));
    }
    return out;
}

void Document::restoreWorld(const world::WorldDocument& world) {
    const auto goals = world_.goals;
    const auto planner = world_.planner;
    world_ = world;
    world_.pins.clear();
    pruneSelection();
    emit worldReset();
    if (goals != world_.goals) emit goalsChanged();
    if (!(planner == world_.planner)) emit plannerSettingsChanged();
}

core::Status Document::setLocalPose(Id id, const geometry::Pose& local) {
    if (auto st = world_.scene.setLocalPose(toEntityId(id), local); !st) return st;
    emit entityChanged(id);
    return {};
}

core::Status Document::setRobotStart(const world::RobotStart& start) {
    world_.robot = start;
    emit entityChanged(kRobotId);
    return {};
}

core::Status Document::rename(Id id, const QString& name) {
    if (auto st = world_.scene.rename(toEntityId(id), name.toStdString()); !st) return st;
    emit structureChanged();
    emit entityChanged(id);
    return {};
}

core::Status Document::reparent(Id id, Id parent, const std::string& surface) {
    if (auto st = world_.scene.reparent(toEntityId(id), toEntityId(parent), surface); !st)
        return st;
    emit structureChanged();
    emit entityChanged(id);
    return {};
}

core::Status Document::setProperties(Id id, const world::Entity& p) {
    world::Entity* e = world_.scene.findMutable(toEntityId(id));
    if (e == nullptr) return core::fail(core::notFound("no entity with id " + std::to_string(id)));
    const world::Entity before = *e;
    e->kind = p.kind;
    e->shapes = p.shapes;
    e->surfaces = p.surfaces;
    e->colour = p.colour;
    e->graspable = p.graspable;
    e->furniture = p.furniture;
    e->table = p.table;
    e->shelf = p.shelf;
    if (e->furniture != world::FurnitureType::None) {
        if (auto st = world::rebuildFurniture(*e); !st) {
            *e = before;
            return st;
        }
    }
    world_.scene.touch();
    if (!(e->local == p.local)) {
        if (auto st = world_.scene.setLocalPose(toEntityId(id), p.local); !st) {
            *e = before;
            return st;
        }
    }
    emit entityChanged(id);
    return {};
}

void Document::setGoals(const std::vector<std::string>& goals) {
    world_.goals = goals;
    emit goalsChanged();
}

void Document::setGoals(const std::vector<std::string>& goals, const Pins& pins) {
    world_.goals = goals;
    pins_ = pins;
    emit goalsChanged();
}

std::optional<geometry::Pose> Document::pinnedWorldPose(Id item) const {
    const auto it = pins_.find(item);
    if (it == pins_.end() || !world_.scene.contains(toEntityId(item))) return std::nullopt;
    const auto surface = world_.scene.surfacePose(toEntityId(it->second.owner), it->second.surface);
    if (!surface) return std::nullopt;
    return *surface * it->second.surface_T_item;
}

void Document::setPlannerSettings(const world::PlannerSettings& settings) {
    world_.planner = settings;
    emit plannerSettingsChanged();
}

void Document::setSelection(const QVector<Id>& ids) {
    QVector<Id> clean;
    for (Id id : ids)
        if ((id == kRobotId || world_.scene.contains(toEntityId(id))) && !clean.contains(id))
            clean.push_back(id);
    if (clean == selection_) return;
    selection_ = clean;
    emit selectionChanged();
}

void Document::toggleSelected(Id id) {
    QVector<Id> next = selection_;
    if (next.contains(id))
        next.removeAll(id);
    else
        next.push_back(id);
    setSelection(next);
}

void Document::pruneSelection() {
    QVector<Id> kept;
    for (Id id : selection_)
        if (id == kRobotId || world_.scene.contains(toEntityId(id))) kept.push_back(id);
    if (kept != selection_) {
        selection_ = kept;
        emit selectionChanged();
    }
}

std::string Document::uniqueName(const std::string& stem) const {
    if (!world_.scene.find(stem)) return stem;
    std::string base = stem;
    // "cube_3" → stem "cube" so duplicates count up instead of piling suffixes.
    if (const auto us = base.rfind('_');
        us != std::string::npos && us + 1 < base.size() &&
        base.find_first_not_of("0123456789", us + 1) == std::string::npos)
        base = base.substr(0, us);
    for (int n = 2;; ++n) {
        std::string candidate = base + "_" + std::to_string(n);
        if (!world_.scene.find(candidate)) return candidate;
    }
}

} // namespace ts::widgets
