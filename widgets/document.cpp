// SPDX-License-Identifier: Apache-2.0
#include "document.h"

#include <algorithm>

#include <QFileInfo>

#include "world/furniture.h"
#include "world/support.h"

namespace ts::widgets {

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
    forcedModified_ = modified;
    if (path_ != path) {
        path_ = path;
        emit filePathChanged(path_);
    }
    emit robotDescriptionChanged();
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
    copy.goals = plannableGoals();
    return copy;
}

std::vector<world::Goal> Document::plannableGoals(QStringList* problems) const {
    std::vector<world::Goal> out;
    for (world::Goal g : world_.goals) {
        std::string why;
        if (g.pin) {
            if (auto pose = world::pinnedPose(world_.scene, g.item(), g.owner(), *g.pin); !pose) {
                why = pose.error().message;
            } else {
                out.push_back(g);
                if (auto clash = world::overlappingPins(world_.scene, out)) why = *clash;
                out.pop_back();
            }
        }
        if (!why.empty()) {
            if (problems)
                problems->push_back(
                    tr("The pinned placement of %1 on %2: %3")
                        .arg(QString::fromStdString(world::argName(g.item(), world_.scene)),
                             QString::fromStdString(world::argName(g.owner(), world_.scene)),
                             QString::fromStdString(why)));
            g.pin.reset();
        }
        out.push_back(std::move(g));
    }
    return out;
}

void Document::restoreWorld(const world::WorldDocument& world) {
    const auto goals = world_.goals;
    const auto planner = world_.planner;
    world_ = world;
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
    // Goals hold ids: they name the entity by its new name already; their text changed.
    if (std::ranges::any_of(world_.goals,
                            [&](const world::Goal& g) { return g.names(toEntityId(id)); }))
        emit goalsChanged();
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
    // A plain object's top surface follows its shapes (a resized tray carries more, a box
    // turned into a sphere carries nothing).
    if (p.furniture == world::FurnitureType::None)
        world::refreshTopSurface(*e, !world_.scene.children(e->id).empty());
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

void Document::setGoals(const std::vector<world::Goal>& goals) {
    world_.goals = goals;
    emit goalsChanged();
}

const world::Goal* Document::pinnedGoalOf(Id item) const {
    for (const auto& g : world_.goals)
        if (g.pin && g.isPlacement() && g.item() == toEntityId(item)) return &g;
    return nullptr;
}

std::optional<geometry::Pose> Document::pinnedWorldPose(Id item) const {
    const world::Goal* g = pinnedGoalOf(item);
    const world::Entity* e = world_.scene.find(toEntityId(item));
    if (g == nullptr || e == nullptr) return std::nullopt;
    const auto surface = world_.scene.surfacePose(g->owner(), g->pin->surface);
    if (!surface) return std::nullopt;
    return *surface *
           geometry::Pose::fromXyzYaw(g->pin->x, g->pin->y, world::restingOffset(*e), g->pin->yaw);
}

void Document::setPlannerSettings(const world::PlannerSettings& settings) {
    world_.planner = settings;
    emit plannerSettingsChanged();
}

void Document::setRobotDescription(const world::RobotDescription& description) {
    world_.robotDescription = description;
    emit robotDescriptionChanged();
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
