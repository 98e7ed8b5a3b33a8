// SPDX-License-Identifier: Apache-2.0
#pragma once

// Autosave: while the document is dirty, a copy is written every `interval` to
// <AppDataLocation>/autosave/autosave-<pid>.xml with a sidecar .ini naming the original file.
// A clean exit deletes both; files left by a process that is no longer running are offered
// for recovery at the next start.

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QVector>

namespace ts::widgets {

class Document;

struct RecoveryCandidate {
    QString autosavePath; ///< the autosaved world
    QString sidecarPath;  ///< its .ini
    QString originalPath; ///< the file it was a copy of (empty: untitled)
    QDateTime written;
};

class Autosave : public QObject {
    Q_OBJECT
public:
    static constexpr int kDefaultIntervalMs = 60'000;

    explicit Autosave(Document* doc, QObject* parent = nullptr);
    ~Autosave() override;

    /// Folder of autosave files (created on demand).
    [[nodiscard]] static QString folder();
    /// Autosaves left behind by processes that are gone (crashes), newest first.
    [[nodiscard]] static QVector<RecoveryCandidate> pendingRecoveries();
    /// Deletes a candidate's files (after it was recovered or declined).
    static void discard(const RecoveryCandidate& candidate);

    void setInterval(int ms) { timer_.setInterval(ms); }
    [[nodiscard]] QString path() const { return path_; }
    /// Writes the copy now if the document is dirty; true when a file was written.
    bool saveNow();
    /// Removes this process's autosave files (clean exit, document saved or closed).
    void removeFile();

signals:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    Document* doc_;
    QTimer timer_;
    QString path_;
    QString sidecar_;
};

} // namespace ts::widgets
