// SPDX-License-Identifier: Apache-2.0
#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "core/version.h"
#include "main_window.h"

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void startsWithMenusAndCloses() {
        ts::widgets::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QStringList titles;
        for (QAction* a : window.menuBar()->actions())
            titles << a->text().remove(QLatin1Char('&'));
        QCOMPARE(titles, (QStringList{"File", "Edit", "View", "Plan", "Help"}));
        QVERIFY(window.findChild<QWidget*>(QStringLiteral("viewport")) != nullptr);
        QVERIFY(window.close());
    }

    void versionWorksWithoutDisplay() {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(TS_STUDIO_EXE), {QStringLiteral("--version")});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 0);
        QCOMPARE(QString::fromUtf8(p.readAllStandardOutput()).trimmed(),
                 QStringLiteral("tamp-studio %1").arg(QString::fromUtf8(ts::core::kVersion)));
    }

    void screenshotWritesWindowImage() {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("shot.png"));
        QProcess p;
        p.start(QStringLiteral(TS_STUDIO_EXE),
                {QStringLiteral("--screenshot"), out, QStringLiteral("--size"),
                 QStringLiteral("640x480")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        const QImage img(out);
        QVERIFY(!img.isNull());
        QCOMPARE(img.size(), QSize(640, 480));
    }

    void screenshotOfABadWorldExitsWithTheError() {
        // Headless: no message box waits for a click; the error goes to stderr, exit 1.
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.xml"));
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("<world version=\"1\">\n  <robot x=0/>\n</world>\n");
        }
        const QString out = dir.filePath(QStringLiteral("x.png"));
        struct Case {
            QString world;
            QString says;
        };
        const Case cases[] = {
            {bad, QStringLiteral("bad.xml:2:12")},
            {dir.filePath(QStringLiteral("missing.xml")), QStringLiteral("no such file")},
            {dir.path(), QStringLiteral("is a folder")}};
        for (const Case& c : cases) {
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
            p.setProcessEnvironment(env);
            p.start(QStringLiteral(TS_STUDIO_EXE), {c.world, QStringLiteral("--screenshot"), out});
            const bool ended = p.waitForFinished(60000);
            if (!ended) p.kill();
            QVERIFY2(ended, qPrintable(c.world));
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 1);
            const QString err = QString::fromUtf8(p.readAllStandardError());
            QVERIFY2(err.contains(c.says), qPrintable(err));
            QVERIFY(!QFile::exists(out));
        }
    }

    void badSizeIsRejected() {
        QProcess p;
        p.start(QStringLiteral(TS_STUDIO_EXE),
                {QStringLiteral("--screenshot"), QStringLiteral("/tmp/x.png"),
                 QStringLiteral("--size"), QStringLiteral("huge")});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 1);
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
