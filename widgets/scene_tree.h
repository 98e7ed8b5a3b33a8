// SPDX-License-Identifier: Apache-2.0
#pragma once

// The scene tree dock's widget: the world's reference tree (furniture → items on it),
// synchronised with the document's selection. Dragging an entity onto another one makes it
// the new reference; dropping it on empty space puts it back in the world frame.

#include <QHash>
#include <QTreeWidget>

#include "document.h"

namespace ts::widgets {

class SceneTree : public QTreeWidget {
    Q_OBJECT
public:
    explicit SceneTree(Document* doc, QWidget* parent = nullptr);

    /// The row of an entity (nullptr if unknown); for tests.
    [[nodiscard]] QTreeWidgetItem* itemFor(Id id) const { return items_.value(id, nullptr); }

signals:
    /// The user dropped `id` onto `newParent` (0 = the world).
    void reparentRequested(quint32 id, quint32 newParent);
    void renameRequested(quint32 id, const QString& name);

protected:
    void dropEvent(QDropEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;

private:
    void rebuild();
    void refreshEntity(quint32 id);
    void pullSelection();
    void pushSelection();
    void fillRow(QTreeWidgetItem* row, const world::Entity& e) const;

    Document* doc_;
    QHash<Id, QTreeWidgetItem*> items_;
    bool syncing_ = false;
};

} // namespace ts::widgets
