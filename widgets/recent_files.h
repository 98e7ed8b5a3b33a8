// SPDX-License-Identifier: Apache-2.0
#pragma once

// The recent-files list, persisted in QSettings under "recentFiles" (most recent first).

#include <QObject>
#include <QStringList>

class QMenu;

namespace ts::widgets {

class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxEntries = 10;

    explicit RecentFiles(QObject* parent = nullptr);

    [[nodiscard]] QStringList files() const { return files_; }
    /// Moves (or inserts) the absolute path to the front and saves the list.
    void add(const QString& path);
    void remove(const QString& path);
    void clear();
    /// Fills `menu` with one action per existing file plus "Clear"; call after a change.
    void populate(QMenu* menu);

signals:
    void changed();
    void openRequested(const QString& path);

private:
    void save();
    QStringList files_;
};

} // namespace ts::widgets
