// SPDX-License-Identifier: Apache-2.0
// The goal model in the editor (issue 15), driven with real key and mouse events: renaming an
// entity renames it in every goal, deleting one drops its goals in the same undo step and
// says so, a goal naming a missing entity is a load error with file:line, an empty tray is a
// destination. And one solve request: the editor's Plan, `tamp solve` and `tamp export-pddl`
// give the same record and PDDL for the same world and seed.
#include <QApplication>
#include <QFile>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include "commands.h"
#include "document.h"
#include "exports.h"
#include "goals_panel.h"
#include "main_window.h"
#include "planning.h"
#include "planning_panel.h"
#include "scene_tree.h"
#include "core/json.h"
#include "tamp/solve_request.h"
#include "viewport.h"
#include "world/furniture.h"
#include "world/goal.h"
#include "world/world_file.h"

using namespace ts;
using namespace ts::widgets;

namespace {

QString source(const char* rel) {
    return QStringLiteral(TS_SOURCE_DIR "/") + QString::fromLatin1(rel);
}

Id idOf(const Document& d, const char* name) {
    const auto* e = d.scene().find(name);
    return e ? toId(e->id) : 0;
}

QStringList goalTexts(const Document& d) {
    QStringList out;
    for (const auto& g : d.world().goals)
        out << QString::fromStdString(world::goalText(g, d.scene()));
    return out;
}

QStringList dockSentences(GoalsPanel* panel) {
    QStringList out;
    auto* list = panel->findChild<QTreeWidget*>(QStringLiteral("goalsList"));
    for (int i = 0; list && i < list->topLevelItemCount(); ++i)
        out << list->topLevelItem(i)->text(0);
    return out;
}

QPoint project(const render::Camera& camera, const Eigen::Vector3d& p, int w, int h) {
    const Eigen::Vector4d clip = camera.projection(double(w) / h) * camera.view() * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {int((ndc.x() * 0.5 + 0.5) * w), int((1.0 - (ndc.y() * 0.5 + 0.5)) * h)};
}

/// A record as JSON text without what depends on the clock (seconds and timing totals).
std::string withoutTimings(const tamp::ExecutionRecord& record) {
    tamp::ExecutionRecord r = record;
    for (auto& it : r.iterations)
        it.seconds = 0;
    r.totals.solver = r.totals.ik = r.totals.armPlanning = r.totals.basePlanning = 0;
    r.totals.sampling = r.totals.wall = 0;
    return core::dumpJson(r.toJson(), 1);
}

std::string problemBody(std::string problem) {
    // The problem's own name differs by design ("tamp-1" in the loop, the file's name in the
    // editor's export); everything after the name line must be the same.
    const auto nl = problem.find('\n');
    return nl == std::string::npos ? problem : problem.substr(nl);
}

/// Opens worlds/tabletop.xml in a shown, active window that discards changes on close.
bool openTabletop(MainWindow& window) {
    window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
        return QMessageBox::Discard;
    });
    if (!window.loadWorld(source("worlds/tabletop.xml"))) return false;
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) return false;
    window.activateWindow();
    return true;
}

} // namespace

class TestGoalsModel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void renameWithF2RenamesTheGoal() {
        MainWindow window(nullptr, false);
        QVERIFY(openTabletop(window));
        Document* doc = window.document();
        const Id cyl = idOf(*doc, "cylinder1");
        QCOMPARE(goalTexts(*doc), QStringList{QStringLiteral("(attached_to cylinder1 table-2)")});
        auto* tree = window.findChild<SceneTree*>(QStringLiteral("sceneTree"));
        QVERIFY(tree != nullptr);
        doc->setSelection({cyl});
        tree->setCurrentItem(tree->itemFor(cyl));
        tree->setFocus();
        QTest::keyClick(tree, Qt::Key_F2);
        QLineEdit* editor = nullptr;
        QTRY_VERIFY((editor = tree->findChild<QLineEdit*>()) != nullptr);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("Cup"));
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(QString::fromStdString(doc->scene().find(toEntityId(cyl))->name),
                     QStringLiteral("Cup"));
        // The goal names the entity, so it follows the new name; Plan would not say
        // "unknown object".
        QCOMPARE(goalTexts(*doc), QStringList{QStringLiteral("(attached_to Cup table-2)")});
        QVERIFY(dockSentences(window.goalsPanel()).front().startsWith(QStringLiteral("Cup rests on")));
        auto planned = tamp::solveOptions(doc->snapshot());
        QVERIFY(planned.has_value());
        QCOMPARE(planned->goal.front().toString(), std::string("(attached_to cup table-2)"));
        // Undo with the keyboard brings both back.
        tree->setFocus();
        QTest::keyClick(tree, Qt::Key_Z, Qt::ControlModifier);
        QTRY_COMPARE(goalTexts(*doc),
                     QStringList{QStringLiteral("(attached_to cylinder1 table-2)")});
    }

    void deleteDropsTheGoalInTheSameUndoStepAndSaysSo() {
        MainWindow window(nullptr, false);
        QVERIFY(openTabletop(window));
        Document* doc = window.document();
        const Id cyl = idOf(*doc, "cylinder1");
        auto* tree = window.findChild<SceneTree*>(QStringLiteral("sceneTree"));
        QVERIFY(tree != nullptr);
        doc->setSelection({cyl});
        tree->setFocus();
        const int steps = doc->undoStack()->count();
        QTest::keyClick(tree, Qt::Key_Delete);
        QTRY_VERIFY(!doc->scene().contains(toEntityId(cyl)));
        QVERIFY(doc->world().goals.empty());
        QVERIFY(dockSentences(window.goalsPanel()).isEmpty());
        QCOMPARE(doc->undoStack()->count(), steps + 1); // one step for both
        QCOMPARE(doc->undoStack()->undoText(),
                 QStringLiteral("Delete cylinder1 and the goal naming it"));
        QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("goal")),
                 qPrintable(window.statusBar()->currentMessage()));
        tree->setFocus();
        QTest::keyClick(tree, Qt::Key_Z, Qt::ControlModifier);
        QTRY_VERIFY(doc->scene().contains(toEntityId(cyl)));
        QCOMPARE(goalTexts(*doc), QStringList{QStringLiteral("(attached_to cylinder1 table-2)")});
    }

    void aGoalNamingAMissingEntityIsALoadErrorWithFileAndLine() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ghost.xml"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<world version=\"1\">\n"
                "<table name=\"t\"><size width=\"1\" depth=\"1\" height=\"0.7\"/></table>\n"
                "<goal>(attached_to ghost t)</goal>\n"
                "</world>\n");
        f.close();
        Document doc;
        auto st = doc.load(path);
        QVERIFY(!st.has_value());
        const QString msg = QString::fromStdString(st.error().format());
        QVERIFY2(msg.contains(QStringLiteral("ghost.xml:3")), qPrintable(msg));
        QVERIFY2(msg.contains(QStringLiteral("'ghost' is not an entity")), qPrintable(msg));
    }

    void anEmptyTrayIsADestinationInTheGoalsDock() {
        MainWindow window(nullptr, false);
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        Document* doc = window.document();
        // A tray (a box) on table-2, as the palette or a file would add it.
        world::Entity tray;
        tray.name = "tray";
        tray.graspable = true;
        tray.shapes.push_back({geometry::Box{Eigen::Vector3d(0.3, 0.25, 0.02)}, {}, {}});
        tray.parent = toEntityId(idOf(*doc, "table-2"));
        tray.parentSurface = "top";
        tray.local = geometry::Pose::fromXyz(0, 0, 0.01);
        world::refreshTopSurface(tray, false);
        QString why;
        QUndoCommand* add = makeAddCommand(doc, {tray}, QStringLiteral("Add tray"), &why);
        QVERIFY2(add != nullptr, qPrintable(why));
        doc->undoStack()->push(add);
        doc->undoStack()->push(new GoalsCommand(doc, {}, QStringLiteral("clear")));
        window.resize(1100, 760);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Viewport* view = window.viewport();
        view->fitToScene();
        GoalsPanel* goals = window.goalsPanel();
        auto* setGoal = goals->findChild<QPushButton*>(QStringLiteral("setGoalButton"));
        QVERIFY(setGoal != nullptr);
        QTest::mouseClick(setGoal, Qt::LeftButton);
        QCOMPARE(view->mode(), Viewport::Mode::SetGoal);
        auto pixelOf = [&](const Eigen::Vector3d& p) {
            return project(view->camera(), p, view->width(), view->height());
        };
        const Id cyl = idOf(*doc, "cylinder1"), trayId = idOf(*doc, "tray");
        QTest::mouseClick(view, Qt::LeftButton, {},
                          pixelOf(doc->scene().worldAabb(toEntityId(cyl)).centre()));
        QCOMPARE(goals->pendingItems(), QVector<Id>{cyl});
        const auto trayTop = doc->scene().surfacePose(toEntityId(trayId), "top");
        QVERIFY(trayTop.has_value());
        QTest::mouseClick(view, Qt::LeftButton, {}, pixelOf(trayTop->position));
        QVERIFY2(goals->lastRefusal().isEmpty(), qPrintable(goals->lastRefusal()));
        QCOMPARE(goalTexts(*doc), QStringList{QStringLiteral("(attached_to cylinder1 tray)")});
    }

    // Issue 15: one solve request. The editor's Plan (the worker), `tamp solve --record` and
    // `tamp export-pddl` on the same world and seed: the same record minus timings, and the
    // same first problem.
    void editorCliAndExportAgree() {
        const QString world = source("worlds/tabletop.xml");
        auto doc = world::loadWorld(world.toStdString());
        QVERIFY(doc.has_value());
        PlanningController controller;
        QSignalSpy done(&controller, &PlanningController::finished);
        QString why;
        QVERIFY2(controller.start(*doc, world, &why), qPrintable(why));
        QVERIFY(done.wait(300000));
        const auto gui = controller.lastResult();
        QVERIFY(gui != nullptr);
        QVERIFY2(gui->status == tamp::SolveStatus::Solved, gui->message.c_str());

        QTemporaryDir dir;
        const QString recordPath = dir.filePath(QStringLiteral("cli.json"));
        QProcess cli;
        cli.start(QStringLiteral(TS_TAMP_EXE),
                  {QStringLiteral("solve"), world, QStringLiteral("--quiet"),
                   QStringLiteral("--record"), recordPath});
        QVERIFY(cli.waitForFinished(300000));
        QCOMPARE(cli.exitCode(), 0);
        auto cliRecord = tamp::ExecutionRecord::read(recordPath.toStdString());
        QVERIFY2(cliRecord.has_value(), cliRecord ? "" : cliRecord.error().format().c_str());
        QCOMPARE(withoutTimings(*cliRecord), withoutTimings(gui->record));

        QProcess exporter;
        exporter.start(QStringLiteral(TS_TAMP_EXE),
                       {QStringLiteral("export-pddl"), world, QStringLiteral("--out"),
                        dir.filePath(QStringLiteral("pddl"))});
        QVERIFY(exporter.waitForFinished(300000));
        QCOMPARE(exporter.exitCode(), 0);
        QFile problem(dir.filePath(QStringLiteral("pddl/problem.pddl")));
        QVERIFY(problem.open(QIODevice::ReadOnly));
        const std::string exported = problem.readAll().toStdString();
        QVERIFY(!gui->record.iterations.empty());
        QCOMPARE(exported, gui->record.iterations.front().problemText);
        // The editor's "current state" export is the same problem (its own name aside).
        auto current = currentStatePddl(*doc, "tabletop");
        QVERIFY2(current.has_value(), current ? "" : current.error().format().c_str());
        QCOMPARE(problemBody(current->problem), problemBody(exported));
    }
};

QTEST_MAIN(TestGoalsModel)
#include "test_goals_model.moc"
