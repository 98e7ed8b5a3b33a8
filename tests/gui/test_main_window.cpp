// SPDX-License-Identifier: Apache-2.0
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
