// SPDX-License-Identifier: Apache-2.0
#include "commands.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include <QObject>

namespace ts::widgets {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

/// Adds `entities` to `world` remapping their ids: an entity's `parent` that names another
/// entity of the list (by its id in the list) is redirected to the new id.
core::Result<QVector<Id>> addRemapped(world::WorldDocument& world,
                                      std::vector<world::Entity> entities, bool uniqueNames,
                                      const Eigen::Vector3d& offset) {
    std::map<Id, Id> remap;
    QVector<Id> added;
    std::set<Id> inList;
    for (const auto& e : entities)
        inList.insert(toId(e.id));
    for (auto& e : entities) {
        const Id oldId = toId(e.id);
        const Id parent = toId(e.parent);
        const bool parentInList = inList.contains(parent) && parent != 0;
        if (parentInList) {
            const auto it = remap.find(parent);
            if (it == remap.end())
                return core::fail(core::internalError("a copied child comes before its parent"));
            e.parent = toEntityId(it->second);
        } else {
            if (parent != 0 && !world.scene.contains(e.parent)) {
                e.parent = world::kWorld;
                e.parentSurface.clear();
            }
            e.local.position += offset;
        }
        if (uniqueNames && world.scene.find(e.name)) {
            // Same rule as Document::uniqueName, on the world being built.
            std::string base = e.name;
            if (const auto us = base.rfind('_');
                us != std::string::npos && us + 1 < base.size() &&
                base.find_first_not_of("0123456789", us + 1) == std::string::npos)
                base = base.substr(0, us);
            for (int n = 2;; ++n) {
                std::string candidate = base + "_" + std::to_string(n);
                if (!world.scene.find(candidate)) {
                    e.name = candidate;
                    break;
                }
            }
        }
        auto id = world.scene.add(e);
        if (!id) return core::fail(id.error());
        remap[oldId] = toId(*id);
        added.push_back(toId(*id));
    }
    return added;
}

} // namespace

// ---- SnapshotCommand -----------------------------------------------------------------

SnapshotCommand::SnapshotCommand(Document* doc, const QString& text, world::WorldDocument before,
                                 world::WorldDocument after, QVector<Id> selectAfter)
    : QUndoCommand(text), doc_(doc), before_(std::move(before)), after_(std::move(after)),
      selectBefore_(doc->selection()), selectAfter_(std::move(selectAfter)) {}

void SnapshotCommand::undo() {
    doc_->restoreWorld(before_);
    doc_->setSelection(selectBefore_);
}

void SnapshotCommand::redo() {
    doc_->restoreWorld(after_);
    doc_->setSelection(selectAfter_);
}

// ---- MoveCommand ---------------------------------------------------------------------

MoveCommand::MoveCommand(Document* doc, std::vector<Change> changes, int dragSerial,
                         const QString& text)
    : QUndoCommand(text.isEmpty() ? QObject::tr("Move") : text), doc_(doc),
      changes_(std::move(changes)), serial_(dragSerial) {
    if (text.isEmpty() && changes_.size() == 1) {
        if (const auto* e = doc_->scene().find(toEntityId(changes_[0].id)))
            setText(QObject::tr("Move %1").arg(qs(e->name)));
    }
}

void MoveCommand::undo() {
    for (auto it = changes_.rbegin(); it != changes_.rend(); ++it)
        (void)doc_->setLocalPose(it->id, it->before);
}

void MoveCommand::redo() {
    for (const auto& c : changes_) {
        if (!doc_->setLocalPose(c.id, c.after)) {
            setObsolete(true);
            return;
        }
    }
}

bool MoveCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const MoveCommand*>(other);
    if (serial_ < 0 || o->serial_ != serial_ || o->changes_.size() != changes_.size()) return false;
    for (std::size_t i = 0; i < changes_.size(); ++i)
        if (changes_[i].id != o->changes_[i].id) return false;
    for (std::size_t i = 0; i < changes_.size(); ++i)
        changes_[i].after = o->changes_[i].after;
    return true;
}

// ---- RenameCommand -------------------------------------------------------------------

RenameCommand::RenameCommand(Document* doc, Id id, const QString& newName)
    : doc_(doc), id_(id), after_(newName) {
    if (const auto* e = doc_->scene().find(toEntityId(id))) before_ = qs(e->name);
    setText(QObject::tr("Rename %1 to %2").arg(before_, after_));
}

void RenameCommand::undo() {
    (void)doc_->rename(id_, before_);
}

void RenameCommand::redo() {
    if (!doc_->rename(id_, after_)) setObsolete(true);
}

// ---- ReparentCommand -----------------------------------------------------------------

ReparentCommand::ReparentCommand(Document* doc, Id id, Id newParent, std::string surface)
    : doc_(doc), id_(id), newParent_(newParent), newSurface_(std::move(surface)) {
    QString parentName = QObject::tr("the world");
    if (const auto* p = doc_->scene().find(toEntityId(newParent))) parentName = qs(p->name);
    if (const auto* e = doc_->scene().find(toEntityId(id))) {
        oldParent_ = toId(e->parent);
        oldSurface_ = e->parentSurface;
        oldLocal_ = e->local;
        setText(QObject::tr("Put %1 on %2").arg(qs(e->name), parentName));
    }
}

void ReparentCommand::undo() {
    if (doc_->reparent(id_, oldParent_, oldSurface_)) (void)doc_->setLocalPose(id_, oldLocal_);
}

void ReparentCommand::redo() {
    if (!doc_->reparent(id_, newParent_, newSurface_)) setObsolete(true);
}

// ---- PropertiesCommand ---------------------------------------------------------------

PropertiesCommand::PropertiesCommand(Document* doc, Id id, world::Entity after, const QString& text,
                                     const QString& mergeKey)
    : QUndoCommand(text), doc_(doc), id_(id), after_(std::move(after)), key_(mergeKey) {
    if (const auto* e = doc_->scene().find(toEntityId(id))) before_ = *e;
}

void PropertiesCommand::undo() {
    (void)doc_->setProperties(id_, before_);
}

void PropertiesCommand::redo() {
    if (!doc_->setProperties(id_, after_)) setObsolete(true);
}

bool PropertiesCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const PropertiesCommand*>(other);
    if (key_.isEmpty() || o->key_ != key_ || o->id_ != id_) return false;
    after_ = o->after_;
    return true;
}

// ---- PlaceOnSurfaceCommand -----------------------------------------------------------

PlaceOnSurfaceCommand::PlaceOnSurfaceCommand(Document* doc, Id id, Id owner, std::string surface,
                                             const geometry::Pose& surface_T_item,
                                             const QString& text)
    : QUndoCommand(text), doc_(doc), id_(id), owner_(owner), surface_(std::move(surface)),
      local_(surface_T_item) {
    if (const auto* e = doc_->scene().find(toEntityId(id))) {
        oldParent_ = toId(e->parent);
        oldSurface_ = e->parentSurface;
        oldLocal_ = e->local;
        if (text.isEmpty()) {
            QString ownerName;
            if (const auto* o = doc_->scene().find(toEntityId(owner))) ownerName = qs(o->name);
            setText(QObject::tr("Place %1 on %2").arg(qs(e->name), ownerName));
        }
    }
}

void PlaceOnSurfaceCommand::undo() {
    if (doc_->reparent(id_, oldParent_, oldSurface_)) (void)doc_->setLocalPose(id_, oldLocal_);
}

void PlaceOnSurfaceCommand::redo() {
    if (!doc_->reparent(id_, owner_, surface_) || !doc_->setLocalPose(id_, local_))
        setObsolete(true);
}

// ---- RobotStartCommand ---------------------------------------------------------------

RobotStartCommand::RobotStartCommand(Document* doc, world::RobotStart after, int dragSerial)
    : QUndoCommand(QObject::tr("Move robot start")), doc_(doc), before_(doc->world().robot),
      after_(std::move(after)), serial_(dragSerial) {}

void RobotStartCommand::undo() {
    (void)doc_->setRobotStart(before_);
}
void RobotStartCommand::redo() {
    (void)doc_->setRobotStart(after_);
}

bool RobotStartCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const RobotStartCommand*>(other);
    if (serial_ < 0 || o->serial_ != serial_) return false;
    after_ = o->after_;
    return true;
}

// ---- GoalsCommand / PlannerSettingsCommand -------------------------------------------

GoalsCommand::GoalsCommand(Document* doc, std::vector<world::Goal> after, const QString& text)
    : QUndoCommand(text), doc_(doc), before_(doc->world().goals), after_(std::move(after)) {}
void GoalsCommand::undo() {
    doc_->setGoals(before_);
}
void GoalsCommand::redo() {
    doc_->setGoals(after_);
}

PlannerSettingsCommand::PlannerSettingsCommand(Document* doc, world::PlannerSettings after)
    : QUndoCommand(QObject::tr("Change planner settings")), doc_(doc),
      before_(doc->world().planner), after_(after) {}
void PlannerSettingsCommand::undo() {
    doc_->setPlannerSettings(before_);
}
void PlannerSettingsCommand::redo() {
    doc_->setPlannerSettings(after_);
}

RobotDescriptionCommand::RobotDescriptionCommand(Document* doc, world::RobotDescription after)
    : QUndoCommand(after.empty() ? QObject::tr("Use the bundled TIAGo")
                                 : QObject::tr("Use robot %1")
                                       .arg(QString::fromStdString(
                                           std::filesystem::path(after.urdf).filename().string()))),
      doc_(doc), before_(doc->world().robotDescription), after_(std::move(after)) {}
void RobotDescriptionCommand::undo() {
    doc_->setRobotDescription(before_);
}
void RobotDescriptionCommand::redo() {
    doc_->setRobotDescription(after_);
}

// ---- structural helpers --------------------------------------------------------------

QUndoCommand* makeAddCommand(Document* doc, std::vector<world::Entity> entities,
                             const QString& text, QString* error) {
    world::WorldDocument before = doc->snapshot();
    world::WorldDocument after = before;
    auto added = addRemapped(after, std::move(entities), true, Eigen::Vector3d::Zero());
    if (!added) {
        if (error) *error = qs(added.error().format());
        return nullptr;
    }
    return new SnapshotCommand(doc, text, std::move(before), std::move(after),
                               added->isEmpty() ? QVector<Id>{} : QVector<Id>{added->front()});
}

QUndoCommand* makeDeleteCommand(Document* doc, const QVector<Id>& ids, QString* error) {
    world::WorldDocument before = doc->snapshot();
    world::WorldDocument after = before;
    std::vector<std::string> names;
    std::vector<world::EntityId> doomed;
    for (Id id : ids) {
        if (id == kRobotId || !after.scene.contains(toEntityId(id))) continue;
        for (auto d : after.scene.descendants(toEntityId(id)))
            doomed.push_back(d);
        doomed.push_back(toEntityId(id));
    }
    if (doomed.empty()) {
        if (error) *error = QObject::tr("Nothing to delete.");
        return nullptr;
    }
    // Children first, so no survivor gets reparented to the world on the way.
    std::ranges::sort(doomed, std::ranges::greater{}, [](world::EntityId e) { return toIndex(e); });
    doomed.erase(std::unique(doomed.begin(), doomed.end()), doomed.end());
    std::size_t goalsDropped = 0;
    for (auto id : doomed) {
        if (const auto* e = after.scene.find(id)) names.push_back(e->name);
        goalsDropped += world::eraseGoalsNaming(after.goals, id);
        if (auto st = after.scene.remove(id); !st) {
            if (error) *error = qs(st.error().format());
            return nullptr;
        }
    }
    QString text = doomed.size() == 1
                       ? QObject::tr("Delete %1").arg(qs(names.front()))
                       : QObject::tr("Delete %n entities", nullptr, int(doomed.size()));
    if (goalsDropped == 1)
        text += QObject::tr(" and the goal naming it");
    else if (goalsDropped > 1)
        text += QObject::tr(" and the %1 goals naming it").arg(goalsDropped);
    return new SnapshotCommand(doc, text, std::move(before), std::move(after), {});
}

std::vector<world::Entity> copyEntities(const Document& doc, const QVector<Id>& ids) {
    std::set<world::EntityId> chosen;
    for (Id id : ids) {
        if (!doc.scene().contains(toEntityId(id))) continue;
        chosen.insert(toEntityId(id));
        for (auto d : doc.scene().descendants(toEntityId(id)))
            chosen.insert(d);
    }
    std::vector<world::Entity> out;
    // Scene order has parents before children.
    for (auto id : doc.scene().ids())
        if (chosen.contains(id)) out.push_back(*doc.scene().find(id));
    return out;
}

QUndoCommand* makePasteCommand(Document* doc, std::vector<world::Entity> entities,
                               const Eigen::Vector3d& offset, const QString& text, QString* error) {
    if (entities.empty()) {
        if (error) *error = QObject::tr("The clipboard is empty.");
        return nullptr;
    }
    world::WorldDocument before = doc->snapshot();
    world::WorldDocument after = before;
    auto added = addRemapped(after, std::move(entities), true, offset);
    if (!added) {
        if (error) *error = qs(added.error().format());
        return nullptr;
    }
    // Select the pasted roots.
    QVector<Id> roots;
    for (Id id : *added) {
        const auto* e = after.scene.find(toEntityId(id));
        if (e && !added->contains(toId(e->parent))) roots.push_back(id);
    }
    return new SnapshotCommand(doc, text, std::move(before), std::move(after), roots);
}

} // namespace ts::widgets
