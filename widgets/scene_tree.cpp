// SPDX-License-Identifier: Apache-2.0
#include "scene_tree.h"

#include <QDropEvent>
#include <QHeaderView>

namespace ts::widgets {

namespace {
constexpr int kIdRole = Qt::UserRole + 1;

QString kindLabel(const world::Entity& e) {
    switch (e.furniture) {
    case world::FurnitureType::Table: return QObject::tr("table");
    case world::FurnitureType::Shelf: return QObject::tr("shelf");
    case world::FurnitureType::None: break;
    }
    if (e.kind == world::EntityKind::Frame) return QObject::tr("frame");
    QString shape;
    if (e.shapes.size() == 1)
        shape = QString::fromUtf8(geometry::toString(geometry::shapeType(e.shapes[0].shape)));
    if (e.kind == world::EntityKind::Furniture)
        return shape.isEmpty() ? QObject::tr("furniture") : shape;
    return e.graspable
               ? QObject::tr("%1, graspable").arg(shape.isEmpty() ? QObject::tr("item") : shape)
               : (shape.isEmpty() ? QObject::tr("item") : shape);
}
} // namespace

SceneTree::SceneTree(Document* doc, QWidget* parent) : QTreeWidget(parent), doc_(doc) {
    setObjectName(QStringLiteral("sceneTree"));
    setColumnCount(2);
    setHeaderLabels({tr("Name"), tr("Kind")});
    header()->setStretchLastSection(true);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setDragDropMode(QAbstractItemView::InternalMove);
    setDragEnabled(true);
    setAcceptDrops(true);
    setDropIndicatorShown(true);
    setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
    connect(doc_, &Document::worldReset, this, &SceneTree::rebuild);
    connect(doc_, &Document::structureChanged, this, &SceneTree::rebuild);
    connect(doc_, &Document::entityChanged, this, &SceneTree::refreshEntity);
    connect(doc_, &Document::selectionChanged, this, &SceneTree::pullSelection);
    connect(this, &QTreeWidget::itemSelectionChanged, this, &SceneTree::pushSelection);
    connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* row, int column) {
        if (syncing_ || column != 0) return;
        const Id id = row->data(0, kIdRole).toUInt();
        const auto* e = doc_->scene().find(toEntityId(id));
        if (e != nullptr && row->text(0) != QString::fromStdString(e->name)) {
            // Deferred: the rename rebuilds the tree, which must not happen inside the
            // editor's own commit of this row.
            const QString name = row->text(0).trimmed();
            QMetaObject::invokeMethod(
                this, [this, id, name] { emit renameRequested(id, name); }, Qt::QueuedConnection);
        }
    });
    rebuild();
}

void SceneTree::fillRow(QTreeWidgetItem* row, const world::Entity& e) const {
    row->setText(0, QString::fromStdString(e.name));
    QString kind = kindLabel(e);
    if (!e.parentSurface.empty())
        kind += tr(" — on %1").arg(QString::fromStdString(e.parentSurface));
    row->setText(1, kind);
    row->setData(0, kIdRole, toId(e.id));
    row->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable |
                  Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled);
}

void SceneTree::rebuild() {
    syncing_ = true;
    // Keep the user's expanded/collapsed state across rebuilds.
    QSet<Id> collapsed;
    for (auto it = items_.cbegin(); it != items_.cend(); ++it)
        if (it.value()->childCount() > 0 && !it.value()->isExpanded()) collapsed.insert(it.key());
    clear();
    items_.clear();
    auto* robot = new QTreeWidgetItem(this);
    robot->setText(0, tr("Robot start"));
    robot->setText(1, tr("TIAGo base pose"));
    robot->setData(0, kIdRole, kRobotId);
    robot->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsDropEnabled);
    items_.insert(kRobotId, robot);
    const world::Scene& scene = doc_->scene();
    scene.forEach([&](const world::Entity& e) {
        QTreeWidgetItem* parentRow =
            e.parent == world::kWorld ? nullptr : items_.value(toId(e.parent));
        auto* row = parentRow ? new QTreeWidgetItem(parentRow) : new QTreeWidgetItem(this);
        fillRow(row, e);
        items_.insert(toId(e.id), row);
    });
    for (auto it = items_.cbegin(); it != items_.cend(); ++it)
        it.value()->setExpanded(!collapsed.contains(it.key()));
    syncing_ = false;
    pullSelection();
}

void SceneTree::refreshEntity(quint32 id) {
    QTreeWidgetItem* row = items_.value(id);
    const auto* e = doc_->scene().find(toEntityId(id));
    if (row == nullptr || e == nullptr) return;
    syncing_ = true;
    fillRow(row, *e);
    syncing_ = false;
}

void SceneTree::pullSelection() {
    syncing_ = true;
    clearSelection();
    QTreeWidgetItem* last = nullptr;
    for (Id id : doc_->selection()) {
        if (QTreeWidgetItem* row = items_.value(id)) {
            row->setSelected(true);
            last = row;
        }
    }
    if (last) scrollToItem(last);
    syncing_ = false;
}

void SceneTree::pushSelection() {
    if (syncing_) return;
    QVector<Id> ids;
    for (QTreeWidgetItem* row : selectedItems())
        ids.push_back(row->data(0, kIdRole).toUInt());
    doc_->setSelection(ids);
}

void SceneTree::dragMoveEvent(QDragMoveEvent* event) {
    QTreeWidget::dragMoveEvent(event);
    QTreeWidgetItem* target = itemAt(event->position().toPoint());
    if (target && target->data(0, kIdRole).toUInt() == kRobotId) event->ignore();
}

void SceneTree::dropEvent(QDropEvent* event) {
    // The document decides the new structure; the tree is rebuilt from it afterwards.
    event->setDropAction(Qt::IgnoreAction);
    event->accept();
    QTreeWidgetItem* target = itemAt(event->position().toPoint());
    Id newParent = 0;
    if (target != nullptr) {
        const DropIndicatorPosition where = dropIndicatorPosition();
        if (where == QAbstractItemView::OnItem) {
            newParent = target->data(0, kIdRole).toUInt();
        } else if (QTreeWidgetItem* p = target->parent()) {
            newParent = p->data(0, kIdRole).toUInt(); // dropped between siblings
        }
    }
    if (newParent == kRobotId) return;
    for (QTreeWidgetItem* row : selectedItems()) {
        const Id id = row->data(0, kIdRole).toUInt();
        if (id == kRobotId || id == newParent) continue;
        QMetaObject::invokeMethod(
            this, [this, id, newParent] { emit reparentRequested(id, newParent); },
            Qt::QueuedConnection);
    }
}

} // namespace ts::widgets
