// SPDX-License-Identifier: Apache-2.0
#include "recent_files.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace ts::widgets {

namespace {
const QString kKey = QStringLiteral("recentFiles");
}

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {
    const QSettings settings;
    files_ = settings.value(kKey).toStringList();
    while (files_.size() > kMaxEntries)
        files_.removeLast();
}

void RecentFiles::add(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    files_.removeAll(abs);
    files_.prepend(abs);
    while (files_.size() > kMaxEntries)
        files_.removeLast();
    save();
}

void RecentFiles::remove(const QString& path) {
    files_.removeAll(QFileInfo(path).absoluteFilePath());
    save();
}

void RecentFiles::clear() {
    files_.clear();
    save();
}

void RecentFiles::save() {
    QSettings settings;
    settings.setValue(kKey, files_);
    emit changed();
}

void RecentFiles::populate(QMenu* menu) {
    menu->clear();
    int n = 0;
    for (const QString& f : files_) {
        if (!QFileInfo::exists(f)) continue;
        ++n;
        const QString label = n < 10 ? QStringLiteral("&%1 %2").arg(n).arg(QFileInfo(f).fileName())
                                     : QFileInfo(f).fileName();
        QAction* a = menu->addAction(label);
        a->setToolTip(QDir::toNativeSeparators(f));
        a->setStatusTip(QDir::toNativeSeparators(f));
        connect(a, &QAction::triggered, this, [this, f] { emit openRequested(f); });
    }
    if (n == 0) menu->addAction(tr("(none)"))->setEnabled(false);
    menu->addSeparator();
    QAction* clearAction = menu->addAction(tr("Clear Recent Files"));
    clearAction->setEnabled(n > 0);
    connect(clearAction, &QAction::triggered, this, &RecentFiles::clear);
}

} // namespace ts::widgets
