// SPDX-License-Identifier: Apache-2.0
// Editor tests: undo commands, file round trip, autosave recovery, dirty-close prompt, bad
// files, viewport golden image and picking, click-to-goal, planning in the worker, cancel,
// exports and "apply result".
#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <thread>

#include "autosave.h"
#include "commands.h"
#include "document.h"
#include "exports.h"
#include "goals_panel.h"
#include "main_window.h"
#include "planning.h"
#include "planning_panel.h"
#include "render/image.h"
#include "scene_tree.h"
#include "tamp/replay.h"
#include "tamp/task_planner.h"
#include "viewport.h"
#include "world/furniture.h"
#include "world/world_file.h"

using namespace ts;
using namespace ts::widgets;

namespace {

QString source(const char* rel) {
    return QStringLiteral(TS_SOURCE_DIR "/") + QString::fromLatin1(rel);
}

/// A table with a box on its top and a free sphere on the floor.
world::WorldDocument smallWorld() {
    world::WorldDocument w;
    w.name = "small";
    auto table =
        world::makeTable("table", world::TableParams{}, geometry::Pose::fromXyz(1.0, 0.0, 0.0));
    const auto tableId = w.scene.add(*table);
    world::Entity box;
    box.name = "box";
    box.graspable = true;
    box.colour = {0.9, 0.2, 0.2, 1.0};
    box.shapes.push_back({geometry::Box{Eigen::Vector3d::Constant(0.06)}, {}, {}});
    box.parent = *tableId;
    box.parentSurface = "top";
    box.local = geometry::Pose::fromXyz(0.1, 0.0, 0.03);
    (void)w.scene.add(box);
    world::Entity ball;
    ball.name = "ball";
    ball.graspable = true;
    ball.shapes.push_back({geometry::Sphere{0.04}, {}, {}});
    ball.local = geometry::Pose::fromXyz(0.0, -1.0, 0.04);
    (void)w.scene.add(ball);
    return w;
}

std::string xmlOf(const Document& d) {
    return world::saveWorldToString(d.world());
}

/// The document's goals as goal text, with the entities' current names.
std::vector<std::string> goalTexts(const Document& d) {
    std::vector<std::string> out;
    for (const auto& g : d.world().goals)
        out.push_back(world::goalText(g, d.scene()));
    return out;
}

/// The number of pinned goals.
std::size_t pinCount(const Document& d) {
    return std::size_t(std::ranges::count_if(d.world().goals, [](const world::Goal& g) {
        return g.pin.has_value();
    }));
}

Id idOf(const Document& d, const char* name) {
    return toId(*d.scene().idOf(name));
}

/// Undo restores the exact world before, redo the exact world after.
void checkRoundTrip(Document& doc, QUndoCommand* cmd) {
    const std::string before = xmlOf(doc);
    doc.undoStack()->push(cmd);
    const std::string after = xmlOf(doc);
    QVERIFY(before != after);
    doc.undoStack()->undo();
    QCOMPARE(xmlOf(doc), before);
    doc.undoStack()->redo();
    QCOMPARE(xmlOf(doc), after);
}

/// Pixel of a world point in a w × h view of `camera`.
QPoint project(const render::Camera& camera, const Eigen::Vector3d& p, int w, int h) {
    const Eigen::Vector4d clip = camera.projection(double(w) / h) * camera.view() * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {int((ndc.x() * 0.5 + 0.5) * w), int((1.0 - (ndc.y() * 0.5 + 0.5)) * h)};
}

} // namespace

class TestEditor : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qputenv("TS_VIEWPORT", "software"); // deterministic golden images (llvmpipe)
        QCoreApplication::setOrganizationName(QStringLiteral("tamp-studio-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_editor"));
        QSettings().clear();
        QDir(Autosave::folder()).removeRecursively();
    }

    void commandsRoundTrip() {
        Document doc;
        doc.reset(smallWorld(), {});
        const Id box = idOf(doc, "box"), table = idOf(doc, "table"), ball = idOf(doc, "ball");

        QString why;
        world::Entity cyl;
        cyl.name = "cyl";
        cyl.shapes.push_back({geometry::Cylinder{0.03, 0.1}, {}, {}});
        cyl.local = geometry::Pose::fromXyz(0.5, 0.5, 0.05);
        checkRoundTrip(doc, makeAddCommand(&doc, {cyl}, QStringLiteral("Add"), &why));
        checkRoundTrip(doc, makeDeleteCommand(&doc, {box}, &why));
        doc.undoStack()->undo(); // the box is back with the same id
        QVERIFY(doc.scene().contains(toEntityId(box)));
        checkRoundTrip(doc, new RenameCommand(&doc, box, QStringLiteral("crate")));
        const auto* e = doc.scene().find(toEntityId(ball));
        geometry::Pose moved = e->local;
        moved.position.x() += 0.3;
        checkRoundTrip(doc, new MoveCommand(&doc, {{ball, e->local, moved}}, 7));
        checkRoundTrip(doc, new ReparentCommand(&doc, ball, table, "top"));
        world::Entity props = *doc.scene().find(toEntityId(box));
        props.colour = {0.1, 0.2, 0.3, 1.0};
        props.graspable = false;
        checkRoundTrip(doc, new PropertiesCommand(&doc, box, props, QStringLiteral("Edit")));
        checkRoundTrip(doc, new GoalsCommand(&doc,
                                             {world::placementGoal(toEntityId(ball),
                                                                   toEntityId(table))},
                                             QStringLiteral("Goal")));
        world::RobotStart r;
        r.x = -0.5;
        r.yaw = 0.3;
        checkRoundTrip(doc, new RobotStartCommand(&doc, r));
        world::PlannerSettings ps;
        ps.seed = 42;
        checkRoundTrip(doc, new PlannerSettingsCommand(&doc, ps));
        checkRoundTrip(doc,
                       makePasteCommand(&doc, copyEntities(doc, {table}), Eigen::Vector3d(0, 2, 0),
                                        QStringLiteral("Paste"), &why));
        // The pasted table brought a copy of its children, under new unique names.
        QVERIFY(doc.scene().find("table_2") != nullptr);
        QCOMPARE(doc.scene().children(*doc.scene().idOf("table_2")).size(),
                 doc.scene().children(toEntityId(table)).size());
        checkRoundTrip(doc, new PlaceOnSurfaceCommand(&doc, idOf(doc, "cyl"), table, "top",
                                                      geometry::Pose::fromXyz(-0.2, 0, 0.05)));
        QCOMPARE(doc.scene().find("cyl")->parent, toEntityId(table));
    }

    void dragsMergeIntoOneStep() {
        Document doc;
        doc.reset(smallWorld(), {});
        const Id ball = idOf(doc, "ball");
        const std::string before = xmlOf(doc);
        for (int i = 1; i <= 10; ++i) {
            const auto* e = doc.scene().find(toEntityId(ball));
            geometry::Pose p = e->local;
            p.position.x() += 0.01;
            doc.undoStack()->push(new MoveCommand(&doc, {{ball, e->local, p}}, 99));
        }
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(std::abs(doc.scene().find(toEntityId(ball))->local.position.x() - 0.1) < 1e-9);
        doc.undoStack()->undo();
        QCOMPARE(xmlOf(doc), before);
        // A different serial starts a new step.
        const auto* e = doc.scene().find(toEntityId(ball));
        doc.undoStack()->push(
            new MoveCommand(&doc, {{ball, e->local, geometry::Pose::fromXyz(1, 1, 0.04)}}, 100));
        doc.undoStack()->push(
            new MoveCommand(&doc, {{ball, e->local, geometry::Pose::fromXyz(2, 1, 0.04)}}, 101));
        QCOMPARE(doc.undoStack()->count(), 2);
    }

    void addSaveReopenGivesSameWorld() {
        MainWindow window;
        window.setErrorHandler(
            [](const QString& t, const QString& m) { QFAIL(qPrintable(t + ": " + m)); });
        QVERIFY(window.newFromTemplate(QStringLiteral("empty")));
        QVERIFY(window.addPrimitive(Primitive::Table) != 0);
        const Id table = idOf(*window.document(), "table");
        window.document()->setSelection({table});
        const Id box = window.addPrimitive(Primitive::Box);
        QVERIFY(box != 0);
        QCOMPARE(window.document()->scene().find(toEntityId(box))->parent, toEntityId(table));
        QVERIFY(window.addPrimitive(Primitive::Sphere) != 0);
        QVERIFY(window.document()->isModified());
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("w.xml"));
        QVERIFY(window.saveWorld(path));
        QVERIFY(!window.document()->isModified());
        const std::string saved = xmlOf(*window.document());
        Document other;
        QVERIFY(other.load(path).has_value());
        QCOMPARE(xmlOf(other), saved);
        QCOMPARE(other.scene().size(), window.document()->scene().size());
    }

    void badFileShowsMessageAndKeepsDocument() {
        MainWindow window;
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        const std::string before = xmlOf(*window.document());
        QTemporaryDir dir;
        const QString bad = dir.filePath(QStringLiteral("bad.xml"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("<world version=\"1\">\n  <object>\n    <name name=\"a\"/>\n    <size x=\"-1\"/>\n "
                " </object>\n</world>\n");
        f.close();
        QString shown;
        window.setErrorHandler([&](const QString&, const QString& m) { shown = m; });
        QVERIFY(!window.loadWorld(bad));
        QVERIFY2(shown.contains(QStringLiteral("bad.xml:")), qPrintable(shown));
        QCOMPARE(xmlOf(*window.document()), before);
        QVERIFY(window.worldPath().endsWith(QStringLiteral("tabletop.xml")));
    }

    void dirtyClosePrompts() {
        MainWindow window;
        window.show();
        QVERIFY(window.newFromTemplate(QStringLiteral("empty")));
        window.addPrimitive(Primitive::Box);
        int asked = 0;
        window.setQuestionHandler(
            [&](const QString&, const QString&, QMessageBox::StandardButtons b) {
                ++asked;
                return (b & QMessageBox::Cancel) ? QMessageBox::Cancel : QMessageBox::No;
            });
        QVERIFY(!window.close());
        QCOMPARE(asked, 1);
        QVERIFY(window.isVisible());
        window.setQuestionHandler(
            [&](const QString&, const QString&, QMessageBox::StandardButtons) {
                ++asked;
                return QMessageBox::Discard;
            });
        QVERIFY(window.close());
        QCOMPARE(asked, 2);
    }

    void autosaveRecovery() {
        QDir(Autosave::folder()).removeRecursively();
        QString crashedCopy;
        {
            MainWindow window;
            QVERIFY(window.newFromTemplate(QStringLiteral("empty")));
            QVERIFY(!window.autosave()->saveNow()); // clean: nothing written
            window.addPrimitive(Primitive::Cylinder);
            QVERIFY(window.autosave()->saveNow());
            QVERIFY(QFile::exists(window.autosave()->path()));
            // Simulate a crash: move the files to a name of a process that does not exist.
            const QString dead =
                QDir(Autosave::folder()).filePath(QStringLiteral("autosave-999999999"));
            QVERIFY(QFile::rename(window.autosave()->path(), dead + QStringLiteral(".xml")));
            QSettings side(dead + QStringLiteral(".ini"), QSettings::IniFormat);
            side.setValue(QStringLiteral("pid"), 999999999);
            side.setValue(QStringLiteral("original"), QString());
            side.sync();
            crashedCopy = dead + QStringLiteral(".xml");
            window.setQuestionHandler(
                [](const QString&, const QString&, QMessageBox::StandardButtons) {
                    return QMessageBox::Discard;
                });
        }
        QCOMPARE(Autosave::pendingRecoveries().size(), 1);
        MainWindow next;
        int asked = 0;
        next.setQuestionHandler([&](const QString&, const QString&, QMessageBox::StandardButtons) {
            ++asked;
            return QMessageBox::Yes;
        });
        QVERIFY(next.offerRecovery());
        QCOMPARE(asked, 1);
        QVERIFY(next.document()->scene().find("cylinder") != nullptr);
        QVERIFY(next.document()->isModified());
        QVERIFY(!QFile::exists(crashedCopy));
        QVERIFY(Autosave::pendingRecoveries().isEmpty());
        // A clean exit leaves no autosave behind.
        QVERIFY(next.autosave()->saveNow());
        next.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
        next.show();
        QVERIFY(next.close());
        QVERIFY(!QFile::exists(next.autosave()->path()));
    }

    void viewportMatchesGoldenAndPicks() {
        Document doc;
        doc.reset(smallWorld(), {});
        Viewport view(&doc);
        view.resize(320, 240);
        view.fitToScene();
        const QImage img =
            view.renderImage(QSize(320, 240)).convertToFormat(QImage::Format_RGBA8888);
        if (img.isNull()) QSKIP("no renderer on this machine (neither OpenGL nor OSMesa)");
        qInfo("viewport back end: %s", qPrintable(view.backendDescription()));
        render::Image actual(img.width(), img.height());
        for (int y = 0; y < img.height(); ++y)
            std::memcpy(actual.at(0, y), img.constScanLine(y), std::size_t(img.width()) * 4);
        const QString golden = source("tests/gui/golden/viewport_small.png");
        if (!QFile::exists(golden) || qEnvironmentVariableIsSet("TS_UPDATE_GOLDEN")) {
            QVERIFY(render::writePng(actual, golden.toStdString()).has_value());
            qWarning("wrote the golden image %s", qPrintable(golden));
        }
        auto expected = render::readPng(golden.toStdString());
        QVERIFY(expected.has_value());
        const auto cmp = render::compareImages(*expected, actual, {12, 0.01});
        if (!cmp.matches) {
            (void)render::writePng(actual,
                                   (QDir::tempPath() + "/viewport_small_actual.png").toStdString());
        }
        QVERIFY2(cmp.matches, cmp.summary().c_str());

        // Picking: the pixel over each entity's centre returns that entity.
        for (const char* name : {"box", "ball", "table"}) {
            const Id id = idOf(doc, name);
            Eigen::Vector3d c = doc.scene().worldAabb(toEntityId(id)).centre();
            if (std::string(name) == "table")
                c.z() = doc.scene().worldAabb(toEntityId(id)).max.z() - 0.005;
            const QPoint px = project(view.camera(), c, 320, 240);
            const auto hit = view.pickAt(px);
            QVERIFY2(hit.has_value(), name);
            QCOMPARE(hit->entityId, id);
        }
        const auto floor =
            view.pickAt(project(view.camera(), Eigen::Vector3d(1.0, -0.7, 0.0), 320, 240));
        QVERIFY(floor.has_value());
        QVERIFY(floor->floor);
    }

    void rubberBandSelects() {
        Document doc;
        doc.reset(smallWorld(), {});
        Viewport view(&doc);
        view.resize(320, 240);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.fitToScene();
        if (!view.renderingAvailable()) QSKIP("no renderer on this machine");
        const Id ball = idOf(doc, "ball"), box = idOf(doc, "box");
        auto band = [&](QPoint from, QPoint to, Qt::KeyboardModifiers mods) {
            QVERIFY(!view.pickAt(from).has_value() || view.pickAt(from)->entityId == 0 ||
                    view.pickAt(from)->floor);
            QTest::mousePress(&view, Qt::LeftButton, mods, from);
            QTest::mouseMove(&view, (from + to) / 2);
            QTest::mouseMove(&view, to);
            QTest::mouseRelease(&view, Qt::LeftButton, mods, to);
        };
        // A band around the ball alone selects it.
        const QPoint b =
            project(view.camera(), doc.scene().worldAabb(toEntityId(ball)).centre(), 320, 240);
        band(b - QPoint(14, 14), b + QPoint(14, 14), Qt::NoModifier);
        QCOMPARE(doc.selection(), QVector<Id>{ball});
        // Ctrl adds a band around the box.
        const QPoint x =
            project(view.camera(), doc.scene().worldAabb(toEntityId(box)).centre(), 320, 240);
        band(x + QPoint(10, -14), x - QPoint(10, -14), Qt::ControlModifier);
        QVERIFY(doc.selection().contains(ball));
        QVERIFY(doc.selection().contains(box));
        // The whole view selects every entity and the robot; undo history is untouched.
        band(QPoint(1, 1), QPoint(318, 238), Qt::NoModifier);
        QCOMPARE(doc.selection().size(), qsizetype(doc.scene().size() + 1));
        QCOMPARE(doc.undoStack()->count(), 0);
    }

    void nudgesHoverStatusAndRecentFiles() {
        MainWindow window(nullptr, false);
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        window.resize(1100, 760);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document* doc = window.document();
        Viewport* view = window.viewport();
        view->setNamedView(render::NamedView::Top);
        const Id cube = idOf(*doc, "cube1");
        doc->setSelection({cube});
        view->setFocus();
        const geometry::Pose start = doc->scene().globalPose(toEntityId(cube));
        // Top view: Right is +x on screen and in the world; a burst of nudges is one step.
        const int steps = doc->undoStack()->count();
        QTest::keyClick(view, Qt::Key_Right);
        QTest::keyClick(view, Qt::Key_Right);
        QTest::keyClick(view, Qt::Key_Up, Qt::ShiftModifier);
        const geometry::Pose moved = doc->scene().globalPose(toEntityId(cube));
        const Eigen::Vector3d d = moved.position - start.position;
        QVERIFY2(std::abs(std::abs(d.x()) - 0.02) < 1e-9 &&
                     std::abs(std::abs(d.y()) - 0.1) < 1e-9 && std::abs(d.z()) < 1e-12,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(d.x()).arg(d.y()).arg(d.z())));
        QCOMPARE(doc->undoStack()->count(), steps + 1);
        QTest::keyClick(view, Qt::Key_BracketLeft);
        const double dyaw =
            std::remainder(doc->scene().globalPose(toEntityId(cube)).yaw() - start.yaw(), 2 * M_PI);
        QVERIFY(std::abs(dyaw - M_PI / 12) < 1e-9);
        doc->undoStack()->undo();
        QVERIFY((doc->scene().globalPose(toEntityId(cube)).position - start.position).norm() <
                1e-12);
        // Hovering the cube names it in the status bar with the world point under the cursor.
        const Eigen::Vector3d c = doc->scene().worldAabb(toEntityId(cube)).centre();
        QTest::mouseMove(view, project(view->camera(), c, view->width(), view->height()));
        auto* hover = window.findChild<QLabel*>(QStringLiteral("hoverLabel"));
        auto* cursor = window.findChild<QLabel*>(QStringLiteral("cursorLabel"));
        QVERIFY(hover && cursor);
        QTRY_VERIFY_WITH_TIMEOUT(hover->text().contains(QStringLiteral("cube1")), 3000);
        QVERIFY2(cursor->text().startsWith(QStringLiteral("x ")), qPrintable(cursor->text()));
        // The opened file is the first recent file, in QSettings and in the menu.
        const QString path = QFileInfo(source("worlds/tabletop.xml")).absoluteFilePath();
        QCOMPARE(QSettings().value(QStringLiteral("recentFiles")).toStringList().value(0), path);
        auto* recent = window.findChild<QMenu*>(QStringLiteral("menuRecent"));
        QVERIFY(recent && !recent->actions().isEmpty());
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
    }

    void templatesMeshImportDropRevertReparent() {
        MainWindow window(nullptr, false);
        QStringList errors;
        window.setErrorHandler([&](const QString&, const QString& m) { errors << m; });
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Yes;
        });
        QVERIFY(window.newFromTemplate(QStringLiteral("library")));
        QVERIFY(window.document()->scene().size() > 10);
        QVERIFY(window.worldPath().isEmpty());
        QTemporaryDir dir;
        // A mesh import adds an item; an unreadable one shows the importer's message.
        const QString stl = dir.filePath(QStringLiteral("wedge.stl"));
        {
            QFile f(stl);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("solid w\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0.05 0 0\n"
                    "vertex 0 0.05 0\nendloop\nendfacet\nfacet normal 0 -1 0\nouter loop\n"
                    "vertex 0 0 0\nvertex 0.05 0 0\nvertex 0 0 0.05\nendloop\nendfacet\n"
                    "endsolid w\n");
        }
        const std::size_t n = window.document()->scene().size();
        const Id mesh = window.importMesh(stl);
        QVERIFY2(mesh != 0, qPrintable(errors.join(QLatin1Char('\n'))));
        QCOMPARE(window.document()->scene().size(), n + 1);
        QVERIFY(window.document()->scene().find("wedge") != nullptr);
        const QString junk = dir.filePath(QStringLiteral("junk.stl"));
        {
            QFile f(junk);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("not a mesh");
        }
        QCOMPARE(window.importMesh(junk), Id(0));
        QVERIFY(!errors.isEmpty() && errors.back().contains(QStringLiteral("junk.stl")));
        QCOMPARE(window.document()->scene().size(), n + 1);
        // Change of reference from the scene tree keeps the world pose; undo restores it.
        const Id table = idOf(*window.document(), "table-2");
        const geometry::Pose before = window.document()->scene().globalPose(toEntityId(mesh));
        emit window.sceneTree()->reparentRequested(mesh, table);
        QCOMPARE(window.document()->scene().find("wedge")->parent, toEntityId(table));
        QVERIFY((window.document()->scene().globalPose(toEntityId(mesh)).position - before.position)
                    .norm() < 1e-9);
        // Dropping a world file opens it (after the unsaved-changes question).
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
        auto* mime = new QMimeData;
        mime->setUrls({QUrl::fromLocalFile(source("worlds/tabletop.xml"))});
        QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, mime, Qt::LeftButton, {});
        QApplication::sendEvent(&window, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(10, 10), Qt::CopyAction, mime, Qt::LeftButton, {});
        QApplication::sendEvent(&window, &drop);
        QVERIFY(window.worldPath().endsWith(QStringLiteral("tabletop.xml")));
        delete mime;
        // Revert discards the edits since the file was opened.
        const std::string opened = xmlOf(*window.document());
        window.addPrimitive(Primitive::Sphere);
        QVERIFY(window.document()->isModified());
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Yes;
        });
        auto* revert = window.findChild<QAction*>(QStringLiteral("actionRevert"));
        QVERIFY(revert && revert->isEnabled());
        revert->trigger();
        QCOMPARE(xmlOf(*window.document()), opened);
        QVERIFY(!window.document()->isModified());
    }

    void propertiesEditPoseInParentAndWorldFrames() {
        MainWindow window(nullptr, false);
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        Document* doc = window.document();
        const Id cube = idOf(*doc, "cube1");
        doc->setSelection({cube});
        auto* worldX = window.findChild<QDoubleSpinBox*>(QStringLiteral("world_x"));
        auto* localX = window.findChild<QDoubleSpinBox*>(QStringLiteral("local_x"));
        auto* localY = window.findChild<QDoubleSpinBox*>(QStringLiteral("local_y"));
        QVERIFY(worldX && localX && localY);
        // table-1's top frame is at x = 1 m, y = 0 (the cube rests on it).
        worldX->setValue(1.2);
        QVERIFY(std::abs(doc->scene().globalPose(toEntityId(cube)).position.x() - 1.2) < 1e-9);
        QVERIFY(std::abs(doc->scene().find(toEntityId(cube))->local.position.x() - 0.2) < 1e-9);
        QVERIFY(std::abs(localX->value() - 0.2) < 1e-9); // the other frame follows
        localY->setValue(0.05);
        QVERIFY(std::abs(doc->scene().globalPose(toEntityId(cube)).position.y() - 0.05) < 1e-9);
        QCOMPARE(doc->scene().find(toEntityId(cube))->parent, *doc->scene().idOf("table-1"));
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QVERIFY(std::abs(doc->scene().find(toEntityId(cube))->local.position.x() + 0.15) < 1e-9);
        QVERIFY(std::abs(doc->scene().find(toEntityId(cube))->local.position.y() - 0.12) < 1e-9);
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
    }

    void clickToGoalOnTabletop() {
        MainWindow window;
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        Document* doc = window.document();
        doc->undoStack()->push(new GoalsCommand(doc, {}, QStringLiteral("clear")));
        GoalsPanel* goals = window.goalsPanel();
        const Id table1 = idOf(*doc, "table-1"), table2 = idOf(*doc, "table-2"),
                 cube = idOf(*doc, "cube1");
        // Furniture first: refused with the reason.
        goals->handleClick(table1, Qt::NoModifier);
        QVERIFY(goals->lastRefusal().contains(QStringLiteral("furniture")));
        goals->handleClick(cube, Qt::NoModifier);
        QCOMPARE(goals->pendingItems(), QVector<Id>{cube});
        goals->handleClick(table2, Qt::NoModifier);
        QVERIFY(goals->lastRefusal().isEmpty());
        QCOMPARE(goalTexts(*doc), std::vector<std::string>{"(attached_to cube1 table-2)"});
        doc->undoStack()->undo();
        QVERIFY(doc->world().goals.empty());
        doc->undoStack()->redo();
        QCOMPARE(goalSentence(doc->world().goals.front(), doc->scene()),
                 QStringLiteral("cube1 rests on table-2"));
        // Too small a destination is refused.
        QVERIFY(goalRefusal(doc->scene(), table1, table2).contains(QStringLiteral("furniture")));
        QVERIFY(goalRefusal(doc->scene(), cube, idOf(*doc, "sphere1")).size() > 0);
    }

    void scriptedViewportClicksSetGoalAndPin() {
        MainWindow window(nullptr, false);
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        window.resize(1100, 760);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        Document* doc = window.document();
        doc->undoStack()->push(new GoalsCommand(doc, {}, QStringLiteral("clear")));
        Viewport* view = window.viewport();
        view->fitToScene();
        GoalsPanel* goals = window.goalsPanel();
        auto* setGoal = goals->findChild<QPushButton*>(QStringLiteral("setGoalButton"));
        QVERIFY(setGoal != nullptr);
        setGoal->setChecked(true);
        QCOMPARE(view->mode(), Viewport::Mode::SetGoal);
        auto pixelOf = [&](const Eigen::Vector3d& p) {
            return project(view->camera(), p, view->width(), view->height());
        };
        const Id cube = idOf(*doc, "cube1"), table2 = idOf(*doc, "table-2");
        const Eigen::Vector3d cubeCentre = doc->scene().worldAabb(toEntityId(cube)).centre();
        const auto top = doc->scene().surfacePose(toEntityId(table2), "top");
        QVERIFY(top.has_value());
        const Eigen::Vector3d spot = *top * Eigen::Vector3d(0.12, -0.08, 0.0);

        // Click the cube, then table-2: the goal atom, no pin.
        QTest::mouseClick(view, Qt::LeftButton, {}, pixelOf(cubeCentre));
        QCOMPARE(goals->pendingItems(), QVector<Id>{cube});
        QTest::mouseClick(view, Qt::LeftButton, {}, pixelOf(spot));
        QVERIFY2(goals->lastRefusal().isEmpty(), qPrintable(goals->lastRefusal()));
        QCOMPARE(goalTexts(*doc), std::vector<std::string>{"(attached_to cube1 table-2)"});
        QCOMPARE(pinCount(*doc), std::size_t(0));
        const QImage unpinned = view->renderImage(view->size());

        // With "pin exact placement": the same clicks pin the cube at the point clicked.
        goals->setPinMode(true);
        QTest::mouseClick(view, Qt::LeftButton, {}, pixelOf(cubeCentre));
        QTest::mouseClick(view, Qt::LeftButton, {}, pixelOf(spot));
        QVERIFY2(goals->lastRefusal().isEmpty(), qPrintable(goals->lastRefusal()));
        QCOMPARE(goalTexts(*doc), std::vector<std::string>{"(attached_to cube1 table-2)"});
        QCOMPARE(pinCount(*doc), std::size_t(1));
        QVERIFY(doc->pinnedGoalOf(cube) != nullptr);
        const world::GoalPin pin = *doc->pinnedGoalOf(cube)->pin;
        QCOMPARE(doc->pinnedGoalOf(cube)->owner(), toEntityId(table2));
        QCOMPARE(pin.surface, std::string("top"));
        const auto pinned = doc->pinnedWorldPose(cube);
        QVERIFY(pinned.has_value());
        // A pixel of a 1100-pixel view is about 5 mm at this distance.
        const double err = (pinned->position - spot).head<2>().norm();
        QVERIFY2(err < 0.02, qPrintable(QString::number(err)));
        QVERIFY(std::abs(pinned->position.z() - (top->position.z() + 0.025)) < 1e-9); // on the top
        // The ghost: the view differs around the pinned spot, and only there.
        const QImage ghosted = view->renderImage(view->size());
        const QPoint px = pixelOf(*pinned * Eigen::Vector3d(0, 0, 0.0));
        QVERIFY(ghosted.pixel(px) != unpinned.pixel(px));
        QCOMPARE(ghosted.pixel(5, 5), unpinned.pixel(5, 5));
        // Undo drops the pin (the goal stays), redo brings it back.
        doc->undoStack()->undo();
        QCOMPARE(pinCount(*doc), std::size_t(0));
        QCOMPARE(doc->world().goals.size(), std::size_t(1));
        doc->undoStack()->redo();
        QCOMPARE(*doc->pinnedGoalOf(cube)->pin, pin);
        // A click off the top refuses the pin with the reason.
        QTest::mouseClick(view, Qt::LeftButton, {}, pixelOf(cubeCentre));
        QTest::mouseClick(view, Qt::LeftButton, {},
                          pixelOf(*top * Eigen::Vector3d(0.299, 0.399, 0.0)));
        QVERIFY(!goals->lastRefusal().isEmpty());
        QCOMPARE(*doc->pinnedGoalOf(cube)->pin, pin);
        // Deleting the goal drops its pin.
        doc->undoStack()->push(new GoalsCommand(doc, {}, QStringLiteral("clear")));
        QCOMPARE(pinCount(*doc), std::size_t(0));
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
    }

    void pinIsSavedReloadedAndMetByThePlan() {
        MainWindow window;
        window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
            return QMessageBox::Discard;
        });
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        Document* doc = window.document();
        doc->undoStack()->push(new GoalsCommand(doc, {}, QStringLiteral("clear")));
        const Id cube = idOf(*doc, "cube1"), table2 = idOf(*doc, "table-2");
        const auto top = doc->scene().surfacePose(toEntityId(table2), "top");
        QVERIFY(top.has_value());
        // The scripted clicks of set-goal mode with "pin exact placement": the cube, then a
        // point near the end of table-2 that faces the robot.
        GoalsPanel* goals = window.goalsPanel();
        goals->setPinMode(true);
        goals->handleClick(cube, Qt::NoModifier);
        goals->handleClick(table2, Qt::NoModifier, *top * Eigen::Vector3d(-0.2, 0.1, 0.0));
        QVERIFY2(goals->lastRefusal().isEmpty(), qPrintable(goals->lastRefusal()));
        QCOMPARE(pinCount(*doc), std::size_t(1));
        const world::GoalPin pin = *doc->pinnedGoalOf(cube)->pin;
        // A second item pinned onto the same spot is refused: both cannot stand there.
        goals->handleClick(idOf(*doc, "cylinder1"), Qt::NoModifier);
        goals->handleClick(table2, Qt::NoModifier, *top * Eigen::Vector3d(-0.21, 0.1, 0.0));
        QVERIFY2(goals->lastRefusal().contains(QStringLiteral("overlap")),
                 qPrintable(goals->lastRefusal()));
        QCOMPARE(pinCount(*doc), std::size_t(1));
        goals->cancelPending();

        // Saved on the goal element, back on load, and a second save is the same file.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("pinned.xml"));
        QVERIFY(window.saveWorld(path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray saved = file.readAll();
        file.close();
        QVERIFY2(saved.contains("<goal surface=\"top\" x=\"-0.") &&
                     saved.contains(">(attached_to cube1 table-2)</goal>"),
                 saved.constData());
        Document reloaded;
        QVERIFY(reloaded.load(path).has_value());
        QCOMPARE(pinCount(reloaded), std::size_t(1));
        const world::Goal* back = reloaded.pinnedGoalOf(idOf(reloaded, "cube1"));
        QVERIFY(back != nullptr);
        QCOMPARE(back->owner(), toEntityId(idOf(reloaded, "table-2")));
        QVERIFY(*back->pin == pin);
        QCOMPARE(QByteArray::fromStdString(reloaded.toXml()), saved);
        QVERIFY(!reloaded.isModified());
        // Undo semantics are unchanged: undoing the goal drops the pin from the next save.
        doc->undoStack()->undo();
        QCOMPARE(pinCount(*doc), std::size_t(0));
        QVERIFY(doc->toXml().find("<goal surface=") == std::string::npos);
        doc->undoStack()->redo();
        QCOMPARE(*doc->pinnedGoalOf(cube)->pin, pin);

        // The worker plans the reloaded world; the cube ends at its pin.
        QVERIFY(window.loadWorld(path));
        doc = window.document();
        QCOMPARE(pinCount(*doc), std::size_t(1));
        PlanningPanel* panel = window.planningPanel();
        QSignalSpy done(panel->controller(), &PlanningController::finished);
        QVERIFY(panel->plan());
        QVERIFY(done.wait(240000));
        const auto result = panel->result();
        QVERIFY(result != nullptr);
        QVERIFY2(result->status == tamp::SolveStatus::Solved, result->message.c_str());
        QVERIFY(std::ranges::find(result->record.goal, "(obj_at cube1 pinned_cube1_pos)") !=
                result->record.goal.end());
        const Id cubeNow = idOf(*doc, "cube1");
        const auto target = doc->pinnedWorldPose(cubeNow);
        QVERIFY(target.has_value());
        const tamp::Replay* replay = panel->replay();
        QVERIFY(replay != nullptr);
        const tamp::ReplayState end = replay->at(replay->duration());
        QVERIFY(std::ranges::find(end.moved, toEntityId(cubeNow)) != end.moved.end());
        const double d =
            (end.scene.globalPose(toEntityId(cubeNow)).position - target->position).norm();
        QVERIFY2(d < tamp::kPinPositionTolerance, qPrintable(QString::number(d)));
    }

    void exportedPddlParsesInOurPlanner() {
        auto w = world::loadWorld(source("worlds/tabletop.xml").toStdString());
        QVERIFY(w.has_value());
        auto pddl = currentStatePddl(*w, "tabletop");
        QVERIFY2(pddl.has_value(), pddl ? "" : pddl.error().format().c_str());
        auto planner = tamp::makePddlPlanner();
        QVERIFY(planner != nullptr);
        const auto outcome = planner->plan(pddl->domain, pddl->problem, {});
        // It must parse and ground; whether the start state alone has a plan depends on the
        // positions the loop samples later.
        QVERIFY2(outcome.status != tamp::PlanStatus::Failed, outcome.error.format().c_str());
        QTemporaryDir dir;
        auto domainPath = writePddl(*pddl, dir.filePath(QStringLiteral("p.pddl")).toStdString());
        QVERIFY(domainPath.has_value());
        QFile problem(dir.filePath(QStringLiteral("p.pddl")));
        QVERIFY(problem.open(QIODevice::ReadOnly));
        QCOMPARE(problem.readAll().toStdString(), pddl->problem);

        // A pinned goal: its position object and obj_at goal are in the export, and our
        // planner reads it and places the cube there.
        auto pinned = world::loadWorld(source("worlds/tabletop-pinned.xml").toStdString());
        QVERIFY(pinned.has_value());
        auto withPin = currentStatePddl(*pinned, "tabletop-pinned");
        QVERIFY2(withPin.has_value(), withPin ? "" : withPin.error().format().c_str());
        QVERIFY(withPin->problem.find("(free_pos table-2 pinned_cube1_pos)") != std::string::npos);
        QVERIFY(withPin->problem.find("(obj_at cube1 pinned_cube1_pos)") != std::string::npos);
        const auto pinPlan = planner->plan(withPin->domain, withPin->problem, {});
        QCOMPARE(pinPlan.status, tamp::PlanStatus::Solved);
        bool atPin = false;
        for (const auto& a : pinPlan.plan)
            atPin |= a.toString().starts_with("(place cube1 table-2 robot pinned_cube1_pos");
        QVERIFY(atPin);
    }

    void planInWorkerAnimateApplyUndo() {
        MainWindow window;
        QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
        Document* doc = window.document();
        // The goal as the user sets it: clear, click the cylinder, click table-2.
        doc->undoStack()->push(new GoalsCommand(doc, {}, QStringLiteral("clear")));
        window.goalsPanel()->handleClick(idOf(*doc, "cylinder1"), Qt::NoModifier);
        window.goalsPanel()->handleClick(idOf(*doc, "table-2"), Qt::NoModifier);
        QCOMPARE(goalTexts(*doc), std::vector<std::string>{"(attached_to cylinder1 table-2)"});
        const std::string before = xmlOf(*doc);
        const world::WorldDocument start = doc->snapshot();
        PlanningPanel* panel = window.planningPanel();
        QSignalSpy done(panel->controller(), &PlanningController::finished);
        QVERIFY(panel->plan());
        QVERIFY(panel->controller()->running());
        QVERIFY(done.wait(240000));
        const auto result = panel->result();
        QVERIFY(result != nullptr);
        QVERIFY2(result->status == tamp::SolveStatus::Solved, result->message.c_str());
        // The animation reaches the final state: the goal item rests on table-2's top.
        const tamp::Replay* replay = panel->replay();
        QVERIFY(replay != nullptr);
        QVERIFY(replay->duration() > 0);
        const tamp::ReplayState end = replay->at(replay->duration());
        const world::EntityId cyl = toEntityId(idOf(*doc, "cylinder1"));
        QVERIFY(std::ranges::find(end.moved, cyl) != end.moved.end());
        const auto top = doc->scene().surfacePose(*doc->scene().idOf("table-2"), "top");
        const Eigen::Vector3d local = top->inverse() * end.scene.globalPose(cyl).position;
        QVERIFY2(
            std::abs(local.x()) < 0.4 && std::abs(local.y()) < 0.4 && local.z() > 0 &&
                local.z() < 0.2,
            qPrintable(QStringLiteral("%1 %2 %3").arg(local.x()).arg(local.y()).arg(local.z())));
        // Export round trip of the record, then apply and undo.
        QTemporaryDir dir;
        const QString json = dir.filePath(QStringLiteral("r.json"));
        QVERIFY(result->record.write(json.toStdString()).has_value());
        auto back = tamp::ExecutionRecord::read(json.toStdString());
        QVERIFY(back.has_value());
        QCOMPARE(back->executedPlan, result->record.executedPlan);
        auto iter = iterationPddl(result->record, 0);
        QVERIFY(iter.has_value());
        QCOMPARE(iter->problem, result->record.iterations.front().problemText);
        QVERIFY(panel->applyResult());
        QCOMPARE(doc->scene().find("cylinder1")->parent, *doc->scene().idOf("table-2"));
        // The applied world is the engine's replay of the record at its end: every entity's
        // pose, parent and surface, and the robot's base.
        const auto& model = tiagoModel();
        QVERIFY(model.has_value());
        const tamp::ReplayState expected =
            tamp::replayAt(result->record, start.scene, start.robot, model->get(),
                           tamp::recordEnd(result->record));
        QCOMPARE(doc->scene().size(), expected.scene.size());
        expected.scene.forEach([&](const world::Entity& e) {
            const world::Entity* applied = doc->scene().find(e.id);
            QVERIFY(applied != nullptr);
            QCOMPARE(applied->parent, e.parent);
            QCOMPARE(applied->parentSurface, e.parentSurface);
            QVERIFY2(doc->scene().globalPose(e.id).isApprox(expected.scene.globalPose(e.id), 1e-9),
                     e.name.c_str());
        });
        QCOMPARE(doc->world().robot.x, expected.q[0]);
        QCOMPARE(doc->world().robot.y, expected.q[1]);
        QCOMPARE(doc->world().robot.yaw, expected.q[2]);
        doc->undoStack()->undo();
        QCOMPARE(xmlOf(*doc), before);
    }

    void cancelStopsQuicklyAndNextRunWorks() {
        // A backend whose every action takes long but polls its stop condition, and a
        // planner that polls too: the loop's cancel path without geometry.
        struct SlowBackend : tamp::Backend {
            tamp::WorldSnapshot snap;
            tamp::WorldSnapshot snapshot() const override { return snap; }
            tamp::ActionOutcome wait(const core::Deadline& stop) {
                while (!stop.stop())
                    std::this_thread::sleep_for(std::chrono::milliseconds(2));
                tamp::ActionOutcome o;
                o.failure.kind = tamp::FailureKind::Cancelled;
                return o;
            }
            tamp::ActionOutcome pick(const tamp::PickRequest&, const core::Deadline& s) override {
                return wait(s);
            }
            tamp::ActionOutcome place(const tamp::PlaceRequest&, const core::Deadline& s) override {
                return wait(s);
            }
            tamp::ActionOutcome moveBase(const tamp::MoveBaseRequest&,
                                         const core::Deadline& s) override {
                return wait(s);
            }
            tamp::ActionOutcome moveArm(const tamp::MoveArmRequest&,
                                        const core::Deadline& s) override {
                return wait(s);
            }
            std::optional<tamp::BasePose> sampleBasePose(const std::string&, core::Rng&) override {
                return tamp::BasePose{};
            }
            std::optional<tamp::ArmPosInfo> samplePlacePosition(const std::string&,
                                                                const std::string& support,
                                                                const std::vector<tamp::Vec3>&,
                                                                core::Rng&) override {
                tamp::ArmPosInfo info;
                info.support = support;
                info.sampled = true;
                return info;
            }
            std::optional<std::string> provablyUnreachable(const std::string&,
                                                           const std::string&) const override {
                return std::nullopt;
            }
            tamp::GoalCheck checkGoal(const std::vector<tamp::Atom>&) const override {
                return {true, {}};
            }
        };
        auto w = world::loadWorld(source("worlds/tabletop.xml").toStdString());
        QVERIFY(w.has_value());
        PlanningController controller;
        controller.setBackendFactory(
            [](const world::WorldDocument& doc) -> core::Result<std::unique_ptr<tamp::Backend>> {
                auto b = std::make_unique<SlowBackend>();
                for (const char* n : {"table-1", "table-2"}) {
                    tamp::ItemInfo i;
                    i.name = n;
                    i.support = true;
                    b->snap.items.push_back(i);
                }
                tamp::ItemInfo c;
                c.name = "cylinder1";
                c.reference = "table-1";
                c.graspable = true;
                b->snap.items.push_back(c);
                (void)doc;
                return std::unique_ptr<tamp::Backend>(std::move(b));
            });
        w->goals = {world::parseGoal("(attached_to cylinder1 table-2)", w->scene).value()};
        for (int run = 0; run < 2; ++run) {
            QSignalSpy done(&controller, &PlanningController::finished);
            QString why;
            QVERIFY2(controller.start(*w, QStringLiteral("tabletop"), &why), qPrintable(why));
            QTest::qWait(300); // well inside an action
            QVERIFY(controller.running());
            controller.cancel();
            QVERIFY(done.wait(5000));
            qInfo("run %d: cancel latency %.1f ms (to finished() %.1f ms)", run + 1,
                  controller.lastCancelLatencyMs(), controller.lastCancelToFinishedMs());
            QVERIFY(controller.lastCancelLatencyMs() >= 0);
            QVERIFY(controller.lastResult() != nullptr);
            QCOMPARE(controller.lastResult()->status, tamp::SolveStatus::Cancelled);
            QVERIFY(!controller.running());
        }
    }

    void cancelOfHardGeometricProblemStopsTheRun() {
        // library.xml with seed 7 keeps the real loop busy for about 30 s (IK, arm and base
        // paths, 60 rounds of replanning: its first plan packs table-2 too tightly). Cancel at
        // a few moments of the run: the run ends as cancelled (not solved, not timed out),
        // long before it would have finished, and the next run starts. How fast it stops is a
        // figure, not a pass mark (the latency is printed; speed belongs in benchmarks).
        auto w = world::loadWorld(source("worlds/library.xml").toStdString());
        QVERIFY(w.has_value());
        QVERIFY(!w->goals.empty());
        w->planner.seed = 7;
        PlanningController controller;
        for (int delayMs : {400, 1500}) {
            QSignalSpy done(&controller, &PlanningController::finished);
            QString why;
            QVERIFY2(controller.start(*w, QStringLiteral("library"), &why), qPrintable(why));
            QTest::qWait(delayMs);
            if (!controller.running()) QSKIP("library.xml (seed 7) finished before the cancel");
            controller.cancel();
            QVERIFY(done.wait(10000));
            const double latency = controller.lastCancelLatencyMs();
            qInfo("cancel after %d ms: loop returned %.1f ms after cancel(), finished() "
                  "%.1f ms after it",
                  delayMs, latency, controller.lastCancelToFinishedMs());
            QVERIFY(controller.lastResult() != nullptr);
            QCOMPARE(controller.lastResult()->status, tamp::SolveStatus::Cancelled);
            QVERIFY(latency >= 0); // the controller saw the cancel before the loop returned
            QVERIFY(!controller.running());
            // Stopped mid-run: the record ends before the loop's iteration limit.
            QVERIFY(controller.lastResult()->record.totals.iterations < w->planner.maxIterations);
        }
    }
};

QTEST_MAIN(TestEditor)
#include "test_editor.moc"
