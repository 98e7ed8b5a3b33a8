// SPDX-License-Identifier: Apache-2.0
#include "autosave.h"

#include <algorithm>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>

#include "document.h"

namespace ts::widgets {

namespace {

bool processAlive(qint64 pid) {
    if (pid <= 0) return false;
    if (pid == QCoreApplication::applicationPid()) return true;
    return QFileInfo::exists(QStringLiteral("/proc/%1").arg(pid));
}

} // namespace

Autosave::Autosave(Document* doc, QObject* parent) : QObject(parent), doc_(doc) {
    const qint64 pid = QCoreApplication::applicationPid();
    path_ = QDir(folder()).filePath(QStringLiteral("autosave-%1.xml").arg(pid));
    sidecar_ = QDir(folder()).filePath(QStringLiteral("autosave-%1.ini").arg(pid));
    timer_.setInterval(kDefaultIntervalMs);
    connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
    timer_.start();
    // A saved (clean) document needs no copy.
    connect(doc_, &Document::modifiedChanged, this, [this](bool modified) {
        if (!modified) removeFile();
    });
}

Autosave::~Autosave() = default;

QString Autosave::folder() {
    const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
                            .filePath(QStringLiteral("autosave"));
    QDir().mkpath(dir);
    return dir;
}

bool Autosave::saveNow() {
    if (!doc_->isModified()) return false;
    if (auto st = doc_->saveCopy(path_); !st) {
        emit failed(QString::fromStdString(st.error().format()));
        return false;
    }
    QSettings side(sidecar_, QSettings::IniFormat);
    side.setValue(QStringLiteral("original"), doc_->filePath());
    side.setValue(QStringLiteral("pid"), QCoreApplication::applicationPid());
    side.setValue(QStringLiteral("written"), QDateTime::currentDateTimeUtc());
    side.sync();
    emit saved(path_);
    return true;
}

void Autosave::removeFile() {
    QFile::remove(path_);
    QFile::remove(sidecar_);
}

QVector<RecoveryCandidate> Autosave::pendingRecoveries() {
    QVector<RecoveryCandidate> out;
    const QDir dir(folder());
    for (const QFileInfo& info :
         dir.entryInfoList({QStringLiteral("autosave-*.xml")}, QDir::Files)) {
        const QString side = dir.filePath(info.completeBaseName() + QStringLiteral(".ini"));
        const QSettings s(side, QSettings::IniFormat);
        const qint64 pid =
            s.value(QStringLiteral("pid"), info.completeBaseName().mid(9).toLongLong())
                .toLongLong();
        if (processAlive(pid)) continue;
        RecoveryCandidate c;
        c.autosavePath = info.absoluteFilePath();
        c.sidecarPath = side;
        c.originalPath = s.value(QStringLiteral("original")).toString();
        c.written = s.value(QStringLiteral("written"), info.lastModified()).toDateTime();
        out.push_back(c);
    }
    std::ranges::sort(out, [](const auto& a, const auto& b) { return a.written > b.written; });
    return out;
}

void Autosave::discard(const RecoveryCandidate& candidate) {
    QFile::remove(candidate.autosavePath);
    QFile::remove(candidate.sidecarPath);
}

} // namespace ts::widgets
