// SPDX-License-Identifier: Apache-2.0
// The editor as a user meets it (issue 15, "the editor defects"; issue 19 item 4 is in
// test_main_window): undo wherever the focus is, Esc, the planning result's lifecycle, where
// new furniture goes, layouts at small window sizes, the goals dock, the gizmo's arrows, the
// timeline's words, export file names, the Help menu, the start camera, "the goal already
// holds", XML errors in words, and undo labels that name the entity. Driven with QTest key
// and mouse events on the offscreen platform.
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include "autosave.h"
#include "commands.h"
#include "core/text_file.h"
#include "document.h"
#include "goals_panel.h"
#include "main_window.h"
#include "planning.h"
#include "planning_panel.h"
#include "render/scene_draw.h"
#include "scene_tree.h"
#include "viewport.h"

using namespace ts;
using namespace ts::widgets;

namespace {

QString source(const char* rel) {
    return QStringLiteral(TS_SOURCE_DIR "/") + QString::fromLatin1(rel);
}

Id idOf(const Document& d, const char* name) {
    const auto id = d.scene().idOf(name);
    return id ? toId(*id) : 0;
}

QPoint project(const render::Camera& camera, const Eigen::Vector3d& p, int w, int h) {
    const Eigen::Vector4d clip = camera.projection(double(w) / h) * camera.view() * p.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {int((ndc.x() * 0.5 + 0.5) * w), int((1.0 - (ndc.y() * 0.5 + 0.5)) * h)};
}

void discardOnClose(MainWindow& window) {
    window.setQuestionHandler([](const QString&, const QString&, QMessageBox::StandardButtons) {
        return QMessageBox::Discard;
    });
}

/// A backend whose every action succeeds at once, without geometry: the loop and the
/// planning dock's handling of a result, in milliseconds.
struct InstantBackend : tamp::Backend {
    tamp::WorldSnapshot snap;
    tamp::WorldSnapshot snapshot() const override { return snap; }
    static tamp::ActionOutcome done() {
        tamp::ActionOutcome o;
        o.ok = true;
        return o;
    }
    tamp::ActionOutcome pick(const tamp::PickRequest&, const core::Deadline&) override {
        return done();
    }
    tamp::ActionOutcome place(const tamp::PlaceRequest&, const core::Deadline&) override {
        return done();
    }
    tamp::ActionOutcome moveBase(const tamp::MoveBaseRequest&, const core::Deadline&) override {
        return done();
    }
    tamp::ActionOutcome moveArm(const tamp::MoveArmRequest&, const core::Deadline&) override {
        return done();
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
    tamp::GoalCheck checkGoal(const std::vector<tamp::Atom>&) const override { return {true, {}}; }
};

BackendFactory instantBackend() {
    return [](const world::WorldDocument& doc) -> core::Result<std::unique_ptr<tamp::Backend>> {
        auto b = std::make_unique<InstantBackend>();
        doc.scene.forEach([&](const world::Entity& e) {
            tamp::ItemInfo i;
            i.name = e.name;
            if (const auto* p = doc.scene.find(e.parent)) i.reference = p->name;
            i.graspable = e.graspable;
            i.support = !e.surfaces.empty();
            b->snap.items.push_back(i);
        });
        return std::unique_ptr<tamp::Backend>(std::move(b));
    };
}

/// Plans the document's goals in the panel's worker and waits for the result.
std::shared_ptr<const tamp::SolveResult> planAndWait(PlanningPanel* panel) {
    QSignalSpy done(panel->controller(), &PlanningController::finished);
    if (!panel->plan()) return nullptr;
    if (!done.wait(120000)) return nullptr;
    return panel->result();
}

QPushButton* button(QWidget* w, const char* name) {
    return w->findChild<QPushButton*>(QString::fromLatin1(name));
}

/// The window shown and active, so window shortcuts and focus behave as on a desktop.
void showActive(MainWindow& window, QSize size = {1280, 800}) {
    window.resize(size);
    window.show();
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
}

/// Opens a bundled world in the window (closing it later discards the edits); shown and
/// active at `size` unless the size is empty.
bool openBundled(MainWindow& window, const char* world, QSize size = {1280, 800}) {
    discardOnClose(window);
    if (!window.loadWorld(source(world))) return false;
    if (!size.isEmpty()) showActive(window, size);
    return !QTest::currentTestFailed();
}

QString copyWorld(const QTemporaryDir& dir, const char* name) {
    const QString to = dir.filePath(QFileInfo(QString::fromLatin1(name)).fileName());
    QFile::copy(source(name), to);
    return to;
}

} // namespace

class TestEditorUsability : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        qputenv("TS_VIEWPORT", "software");
        QCoreApplication::setOrganizationName(QStringLiteral("tamp-studio-tests"));
        QCoreApplication::setApplicationName(QStringLiteral("test_editor_usability"));
        QSettings().clear();
        QDir(Autosave::folder()).removeRecursively();
    }

    // 1. Ctrl+Z after editing a Properties field undoes the edit without clicking the view;
    //    inside a line edit being typed in it undoes the typing.
    void undoWorksWhereverTheFocusIs() {
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml"));
        Document* doc = window.document();
        const Id cube = idOf(*doc, "cube1");
        doc->setSelection({cube});
        auto* worldX = window.findChild<QDoubleSpinBox*>(QStringLiteral("world_x"));
        QVERIFY(worldX);
        const double x0 = doc->scene().globalPose(toEntityId(cube)).position.x();
        worldX->setFocus(Qt::OtherFocusReason);
        QTRY_VERIFY(worldX->hasFocus() || worldX->isAncestorOf(QApplication::focusWidget()));
        QWidget* focus = QApplication::focusWidget();
        QTest::keyClick(focus, Qt::Key_Up);
        const double x1 = doc->scene().globalPose(toEntityId(cube)).position.x();
        QVERIFY2(x1 > x0, qPrintable(QStringLiteral("%1 %2").arg(x0).arg(x1)));
        QCOMPARE(doc->undoStack()->count(), 1);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc->undoStack()->index(), 0);
        QVERIFY(std::abs(doc->scene().globalPose(toEntityId(cube)).position.x() - x0) < 1e-12);
        QVERIFY(std::abs(worldX->value() - x0) < 1e-3); // the field shows the undone value
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z,
                        Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(doc->undoStack()->index(), 1);
        QVERIFY(std::abs(doc->scene().globalPose(toEntityId(cube)).position.x() - x1) < 1e-12);

        // The scene tree has the focus: Ctrl+Z undoes too.
        window.sceneTree()->setFocus(Qt::OtherFocusReason);
        QTest::keyClick(window.sceneTree(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(doc->undoStack()->index(), 0);

        // Typing a name: Ctrl+Z undoes the typing, not the document.
        doc->undoStack()->redo();
        auto* name = window.findChild<QLineEdit*>(QStringLiteral("propName"));
        QVERIFY(name);
        name->setFocus(Qt::OtherFocusReason);
        name->end(false);
        QTest::keyClicks(name, QStringLiteral("xy"));
        QCOMPARE(name->text(), QStringLiteral("cube1xy"));
        QTest::keyClick(name, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY2(name->text().size() < 7, qPrintable(name->text()));
        QCOMPARE(doc->undoStack()->index(), 1);
        name->setText(QStringLiteral("cube1"));
    }

    // 2. Esc in set-goal mode leaves the mode: button released, actions unchecked, no lit
    //    surfaces, and the next click selects again.
    void escapeLeavesSetGoalMode() {
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml"));
        auto* setGoal = button(window.goalsPanel(), "setGoalButton");
        auto* action = window.findChild<QAction*>(QStringLiteral("actionSetGoal"));
        QVERIFY(setGoal && action);
        window.findChild<QDockWidget*>(QStringLiteral("dockGoals"))->raise();
        QTest::mouseClick(setGoal, Qt::LeftButton);
        QVERIFY(setGoal->isChecked());
        QCOMPARE(window.viewport()->mode(), Viewport::Mode::SetGoal);
        Viewport* view = window.viewport();
        view->setFocus(Qt::OtherFocusReason);
        QTest::keyClick(view, Qt::Key_Escape);
        QCOMPARE(view->mode(), Viewport::Mode::Edit);
        QVERIFY(!setGoal->isChecked());
        QVERIFY(!action->isChecked());
        // Back in edit mode: a click on the cube selects it (no goal click).
        const Id cube = idOf(*window.document(), "cube1");
        const auto centre = window.document()->scene().worldAabb(toEntityId(cube)).centre();
        QTest::mouseClick(view, Qt::LeftButton, {},
                          project(view->camera(), centre, view->width(), view->height()));
        QCOMPARE(window.document()->selection(), QVector<Id>{cube});
        QVERIFY(window.goalsPanel()->pendingItems().isEmpty());
        // Esc with the focus on the Set goal button itself ends the mode too.
        QTest::mouseClick(setGoal, Qt::LeftButton);
        QCOMPARE(view->mode(), Viewport::Mode::SetGoal);
        setGoal->setFocus(Qt::OtherFocusReason);
        QTest::keyClick(setGoal, Qt::Key_Escape);
        QCOMPARE(view->mode(), Viewport::Mode::Edit);
        QVERIFY(!setGoal->isChecked() && !action->isChecked());
    }

    // 3. A result belongs to the world and the edit state it was computed for.
    void resultBelongsToItsWorldAndEditState() {
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml"));
        PlanningPanel* panel = window.planningPanel();
        panel->controller()->setBackendFactory(instantBackend());
        auto* apply = button(panel, "applyButton");
        auto* status = panel->findChild<QLabel*>(QStringLiteral("planStatus"));
        auto* timeline = panel->findChild<QTreeWidget*>(QStringLiteral("timeline"));
        auto* plan = panel->findChild<QListWidget*>(QStringLiteral("currentPlan"));
        QVERIFY(apply && status && timeline && plan);
        const auto first = planAndWait(panel);
        QVERIFY(first != nullptr);
        QVERIFY2(first->status == tamp::SolveStatus::Solved, first->message.c_str());
        QVERIFY(!first->record.executedPlan.empty());
        QVERIFY(apply->isEnabled());
        QVERIFY(timeline->topLevelItemCount() > 0);

        // An edit marks it out of date: no Apply; undoing the edit makes it current again.
        Document* doc = window.document();
        const Id cube = idOf(*doc, "cube1");
        doc->setSelection({cube});
        window.viewport()->setFocus(Qt::OtherFocusReason);
        QTest::keyClick(window.viewport(), Qt::Key_Right);
        QVERIFY(panel->resultStale());
        QVERIFY(!apply->isEnabled());
        QVERIFY(!panel->applyResult());
        QVERIFY2(status->text().contains(QStringLiteral("Out of date")),
                 qPrintable(status->text()));
        doc->undoStack()->undo();
        QVERIFY(!panel->resultStale());
        QVERIFY(apply->isEnabled());

        // A new run clears the old result at once: nothing of it stays applicable.
        QSignalSpy done(panel->controller(), &PlanningController::finished);
        QVERIFY(panel->plan());
        QVERIFY(panel->result() == nullptr);
        QVERIFY(!apply->isEnabled());
        QCOMPARE(timeline->topLevelItemCount(), 0);
        QVERIFY(done.wait(120000));
        QVERIFY(panel->result() != nullptr);

        // Opening another world forgets it: status, plan, timeline, slider, Play, Apply.
        QVERIFY(window.openWorld(source("worlds/shelf.xml")));
        QVERIFY(panel->result() == nullptr);
        QVERIFY(!apply->isEnabled());
        QCOMPARE(timeline->topLevelItemCount(), 0);
        QCOMPARE(plan->count(), 0);
        QVERIFY(!button(panel, "playButton")->isEnabled());
        QVERIFY(!panel->findChild<QSlider*>(QStringLiteral("timeSlider"))->isEnabled());
        QVERIFY2(!status->text().contains(QStringLiteral("Solved")), qPrintable(status->text()));
        auto* exportPlan = window.findChild<QAction*>(QStringLiteral("actionExportPlan"));
        QStringList errors;
        window.setErrorHandler([&](const QString&, const QString& m) { errors << m; });
        exportPlan->trigger();
        QCOMPARE(errors.size(), 1);
        QVERIFY(errors.front().contains(QStringLiteral("Plan first")));
    }

    // 4. New furniture from the palette goes to a free spot in front of the robot.
    void paletteFurnitureLandsOnAFreeSpotInFrontOfTheRobot() {
        MainWindow window(nullptr, false);
        discardOnClose(window);
        showActive(window);
        auto* table = window.findChild<QToolButton*>(QStringLiteral("paletteTable"));
        auto* shelf = window.findChild<QToolButton*>(QStringLiteral("paletteShelf"));
        QVERIFY(table && shelf);
        for (const char* world : {"", "worlds/tabletop.xml"}) {
            if (*world)
                QVERIFY(window.loadWorld(source(world)));
            else
                QVERIFY(window.newFromTemplate(QStringLiteral("empty")));
            Document* doc = window.document();
            for (QToolButton* b : {table, shelf, table}) {
                const std::size_t before = doc->scene().size();
                QTest::mouseClick(b, Qt::LeftButton);
                QCOMPARE(doc->scene().size(), before + 1);
                const Id added = doc->selection().value(0);
                QVERIFY(added != 0);
                const geometry::Aabb box = doc->scene().worldAabb(toEntityId(added));
                const auto& robot = doc->world().robot;
                const Eigen::Vector2d forward(std::cos(robot.yaw), std::sin(robot.yaw));
                const Eigen::Vector2d centre = box.centre().head<2>();
                QVERIFY((centre - Eigen::Vector2d(robot.x, robot.y)).dot(forward) > 0.5);
                // Clear of the robot's base and of every other entity.
                const double r = 0.3;
                QVERIFY(box.min.x() > robot.x + r || box.max.x() < robot.x - r ||
                        box.min.y() > robot.y + r || box.max.y() < robot.y - r);
                doc->scene().forEach([&](const world::Entity& e) {
                    if (toId(e.id) == added) return;
                    if (doc->scene().isAncestor(toEntityId(added), e.id)) return;
                    const geometry::Aabb o = doc->scene().worldAabb(e.id);
                    if (o.empty()) return;
                    const bool apart = box.min.x() >= o.max.x() || box.max.x() <= o.min.x() ||
                                       box.min.y() >= o.max.y() || box.max.y() <= o.min.y();
                    QVERIFY2(apart, e.name.c_str());
                });
            }
        }
    }

    // 5. The default layout keeps the view at least half the window at 1280×800 and
    //    1024×700 with a usable timeline; the planning dock collapses; a restart restores a
    //    consistent window and dock sizes.
    void layoutsKeepTheViewAndRestoreConsistently() {
        QSettings().clear();
        for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
            MainWindow window(nullptr, true);
            discardOnClose(window);
            showActive(window, size);
            QTest::qWait(50);
            QCOMPARE(window.size(), size);
            const QSize view = window.viewport()->size();
            QVERIFY2(view.width() * 2 >= size.width() && view.height() * 2 >= size.height(),
                     qPrintable(QStringLiteral("%1x%2 in %3x%4")
                                    .arg(view.width())
                                    .arg(view.height())
                                    .arg(size.width())
                                    .arg(size.height())));
            auto* timeline = window.findChild<QWidget*>(QStringLiteral("timeline"));
            auto* chart = window.findChild<QWidget*>(QStringLiteral("solverChart"));
            QVERIFY2(timeline->height() >= 60 && chart->height() >= 60,
                     qPrintable(QStringLiteral("timeline %1, chart %2")
                                    .arg(timeline->height())
                                    .arg(chart->height())));
            // The whole planning panel fits its dock: nothing hides behind a scroll bar.
            auto* planScroll =
                qobject_cast<QScrollArea*>(window.planningPanel()->parentWidget()->parentWidget());
            QVERIFY(planScroll);
            QVERIFY2(!planScroll->verticalScrollBar()->isVisible(),
                     qPrintable(QStringLiteral("panel needs %1 of %2 pixels; widget %3, max %4")
                                    .arg(window.planningPanel()->minimumSizeHint().height())
                                    .arg(planScroll->viewport()->height())
                                    .arg(planScroll->widget()->height())
                                    .arg(planScroll->verticalScrollBar()->maximum())));
            // Collapsed: the dock gives its height to the view; expanded again: back.
            auto* collapse = window.findChild<QToolButton*>(QStringLiteral("collapseButton"));
            QVERIFY(collapse);
            QTest::mouseClick(collapse, Qt::LeftButton);
            QTRY_VERIFY(window.viewport()->height() > view.height() + 60);
            QVERIFY(!timeline->isVisible());
            QTest::mouseClick(collapse, Qt::LeftButton);
            QTRY_VERIFY2(std::abs(window.viewport()->height() - view.height()) < 12,
                         qPrintable(QStringLiteral("view height %1 after, %2 before")
                                        .arg(window.viewport()->height())
                                        .arg(view.height())));
            QVERIFY(timeline->isVisible());
        }
        // A restart: the same window size and dock sizes as at the close.
        QSettings().clear();
        QSize viewBefore, planBefore;
        {
            MainWindow window(nullptr, true);
            discardOnClose(window);
            showActive(window, QSize(1024, 700));
            auto* plan = window.findChild<QDockWidget*>(QStringLiteral("dockPlanning"));
            window.resizeDocks({plan}, {200}, Qt::Vertical);
            QTest::qWait(50);
            viewBefore = window.viewport()->size();
            planBefore = plan->size();
            QVERIFY(window.close());
        }
        MainWindow again(nullptr, true);
        discardOnClose(again);
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QTest::qWait(50);
        QCOMPARE(again.size(), QSize(1024, 700));
        const QSize planAfter =
            again.findChild<QDockWidget*>(QStringLiteral("dockPlanning"))->size();
        QVERIFY2(std::abs(planAfter.height() - planBefore.height()) <= 4 &&
                     std::abs(again.viewport()->width() - viewBefore.width()) <= 4 &&
                     std::abs(again.viewport()->height() - viewBefore.height()) <= 4,
                 qPrintable(QStringLiteral("plan %1 → %2, view %3x%4 → %5x%6")
                                .arg(planBefore.height())
                                .arg(planAfter.height())
                                .arg(viewBefore.width())
                                .arg(viewBefore.height())
                                .arg(again.viewport()->width())
                                .arg(again.viewport()->height())));
        QSettings().clear();
    }

    // 6. The goals dock at its default width: no button clipped, every sentence in a tooltip.
    void goalsDockShowsWholeSentencesAndButtons() {
        for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
            MainWindow window(nullptr, false);
            discardOnClose(window);
            QVERIFY(window.loadWorld(source("worlds/library.xml")));
            showActive(window, size);
            window.findChild<QDockWidget*>(QStringLiteral("dockGoals"))->raise();
            QTest::qWait(50);
            GoalsPanel* goals = window.goalsPanel();
            auto* scroll = qobject_cast<QScrollArea*>(goals->parentWidget()->parentWidget());
            QVERIFY(scroll);
            const QRect visible = scroll->viewport()->rect();
            for (auto* b : goals->findChildren<QPushButton*>()) {
                const QRect r(b->mapTo(scroll->viewport(), QPoint(0, 0)), b->size());
                QVERIFY2(visible.contains(r),
                         qPrintable(QStringLiteral("%1 at %2,%3 %4x%5 outside %6x%7 (window %8)")
                                        .arg(b->objectName())
                                        .arg(r.x())
                                        .arg(r.y())
                                        .arg(r.width())
                                        .arg(r.height())
                                        .arg(visible.width())
                                        .arg(visible.height())
                                        .arg(size.width())));
                QVERIFY2(b->width() >= b->minimumSizeHint().width(), qPrintable(b->objectName()));
            }
            auto* list = goals->findChild<QTreeWidget*>(QStringLiteral("goalsList"));
            QVERIFY(list->topLevelItemCount() > 0);
            for (int i = 0; i < list->topLevelItemCount(); ++i) {
                QTreeWidgetItem* row = list->topLevelItem(i);
                QVERIFY2(row->toolTip(0).contains(row->text(0)), qPrintable(row->text(0)));
                QVERIFY(row->toolTip(0).contains(row->text(1)));
            }
        }
    }

    // 7. The gizmo's arrow is grabbed along its shaft, a few pixels off its centre line too.
    void gizmoShaftCanBeGrabbed() {
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml", QSize(1100, 760)));
        Document* doc = window.document();
        Viewport* view = window.viewport();
        const Id cube = idOf(*doc, "cube1");
        doc->setSelection({cube});
        const Eigen::Vector3d c = doc->scene().worldAabb(toEntityId(cube)).centre();
        const double s = view->gizmoSize();
        auto px = [&](const Eigen::Vector3d& p) {
            return project(view->camera(), p, view->width(), view->height());
        };
        // Halfway along the x arrow's shaft, 3 pixels beside it.
        const QPoint a = px(c + Eigen::Vector3d::UnitX() * (0.3 * s));
        const QPoint b = px(c + Eigen::Vector3d::UnitX() * (0.7 * s));
        const QPointF along = QPointF(b - a) / std::hypot(b.x() - a.x(), b.y() - a.y());
        const QPointF normal(-along.y(), along.x());
        const QPoint grab = (QPointF(a + b) / 2 + 3 * normal).toPoint();
        QCOMPARE(view->gizmoHandleNear(grab), kGizmoX);
        const geometry::Pose start = doc->scene().globalPose(toEntityId(cube));
        QTest::mousePress(view, Qt::LeftButton, {}, grab);
        QTest::mouseMove(view, grab + (along * 10).toPoint());
        QTest::mouseMove(view, grab + (along * 30).toPoint());
        QTest::mouseRelease(view, Qt::LeftButton, {}, grab + (along * 30).toPoint());
        const geometry::Pose end = doc->scene().globalPose(toEntityId(cube));
        QCOMPARE(doc->selection(), QVector<Id>{cube});
        QVERIFY2(end.position.x() - start.position.x() > 0.01,
                 qPrintable(QString::number(end.position.x() - start.position.x())));
        QVERIFY(std::abs(end.position.y() - start.position.y()) < 1e-9);
        QVERIFY(std::abs(end.position.z() - start.position.z()) < 1e-9);
        // 14. The undo label names what moved.
        QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Move cube1"));
    }

    // 8. The timeline says what each iteration did, in words and colours.
    void timelineWordsSayWhatHappened() {
        tamp::IterationRecord noPlan;
        noPlan.index = 1;
        noPlan.planStatus = tamp::PlanStatus::NoPlan;
        noPlan.sampled = {"pos_table-2_1", "pos_table-2_2"};
        tamp::IterationRecord failed;
        failed.index = 2;
        failed.planStatus = tamp::PlanStatus::Solved;
        failed.plan = {"(move_base robot base_0 base_1)", "(pick cube3 table-1 robot p1 base_1)"};
        failed.failedAction = "(pick cube3 table-1 robot p1 base_1)";
        failed.failure = "IK hits cube3";
        tamp::IterationRecord executed;
        executed.index = 3;
        executed.planStatus = tamp::PlanStatus::Solved;
        executed.plan = {"(move_base robot base_0 base_1)"};
        executed.executedActions = 1;
        const auto a = iterationOutcome(noPlan), b = iterationOutcome(failed),
                   c = iterationOutcome(executed);
        QCOMPARE(a.text, QStringLiteral("no plan yet — sampled 2 positions"));
        QCOMPARE(b.text, QStringLiteral("failed: IK hits cube3"));
        QCOMPARE(c.text, QStringLiteral("executed"));
        // Three outcomes, three colours: a no-plan round is not drawn as a geometry failure.
        QVERIFY(outcomeColour(a.kind) != outcomeColour(b.kind));
        QVERIFY(outcomeColour(a.kind) != outcomeColour(c.kind));
        QVERIFY(outcomeColour(b.kind) != outcomeColour(c.kind));

        // The dock's rows and bars after a run.
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml", {}));
        PlanningPanel* panel = window.planningPanel();
        panel->controller()->setBackendFactory(instantBackend());
        const auto result = planAndWait(panel);
        QVERIFY(result != nullptr);
        auto* timeline = panel->findChild<QTreeWidget*>(QStringLiteral("timeline"));
        QCOMPARE(timeline->topLevelItemCount(), int(result->record.iterations.size()));
        auto* chart = panel->findChild<SolverChart*>(QStringLiteral("solverChart"));
        for (int i = 0; i < timeline->topLevelItemCount(); ++i) {
            const auto outcome = iterationOutcome(result->record.iterations[std::size_t(i)]);
            QCOMPARE(timeline->topLevelItem(i)->text(1), outcome.text);
            QCOMPARE(timeline->topLevelItem(i)->foreground(1).color(), outcomeColour(outcome.kind));
            QCOMPARE(chart->outcomes().at(std::size_t(i)), outcome.kind);
        }
        QCOMPARE(timeline->topLevelItem(timeline->topLevelItemCount() - 1)->text(1),
                 QStringLiteral("executed"));
    }

    // 9. Export dialogs start in the world file's folder, each with its own file name.
    void exportDialogsDefaultToTheWorldFolderAndDistinctNames() {
        QTemporaryDir dir;
        const QString world = copyWorld(dir, "worlds/tabletop.xml");
        MainWindow window(nullptr, false);
        discardOnClose(window);
        QVERIFY(window.loadWorld(world));
        QStringList starts;
        window.setSaveFileHandler([&](const QString&, const QString& start, const QString&) {
            starts << start;
            return QString();
        });
        PlanningPanel* panel = window.planningPanel();
        panel->controller()->setBackendFactory(instantBackend());
        QVERIFY(planAndWait(panel) != nullptr);
        for (const char* name : {"actionExportPng", "actionExportPddl", "actionExportIterationPddl",
                                 "actionExportPlan", "actionExportRecord"}) {
            auto* a = window.findChild<QAction*>(QString::fromLatin1(name));
            QVERIFY2(a, name);
            a->trigger();
        }
        QCOMPARE(starts.size(), 5);
        for (const QString& s : starts)
            QCOMPARE(QFileInfo(s).absolutePath(), QFileInfo(dir.path()).absoluteFilePath());
        QCOMPARE(QSet<QString>(starts.begin(), starts.end()).size(), starts.size());
        QCOMPARE(QFileInfo(starts[1]).fileName(), QStringLiteral("tabletop.pddl"));
        QCOMPARE(QFileInfo(starts[2]).fileName(), QStringLiteral("tabletop-iteration-1.pddl"));
    }

    // 9b. File ▸ Export ▸ ROS trajectories: refused without a result, then (a real tabletop
    // solve) a folder whose plan.yaml lists the files written, and the notes in the log.
    void exportRosWritesAFolderOfStepsAfterAPlan() {
        QTemporaryDir dir;
        const QString world = copyWorld(dir, "worlds/tabletop.xml");
        MainWindow window(nullptr, false);
        discardOnClose(window);
        QVERIFY(window.loadWorld(world));
        QStringList errors, starts;
        window.setErrorHandler([&](const QString&, const QString& text) { errors << text; });
        const QString target = QDir(dir.path()).filePath(QStringLiteral("out-ros"));
        window.setSaveFileHandler([&](const QString&, const QString& start, const QString&) {
            starts << start;
            return target;
        });
        auto* action = window.findChild<QAction*>(QStringLiteral("actionExportRos"));
        QVERIFY(action);
        auto* menu = window.findChild<QMenu*>(QStringLiteral("menuExport"));
        QVERIFY(menu && menu->actions().contains(action));
        action->trigger();
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors[0].contains(QStringLiteral("Plan first")), qPrintable(errors[0]));
        QVERIFY(starts.isEmpty());
        QVERIFY(!QFileInfo::exists(target));

        PlanningPanel* panel = window.planningPanel(); // the real backend
        const auto result = planAndWait(panel);
        QVERIFY(result != nullptr);
        QVERIFY2(result->status == tamp::SolveStatus::Solved, result->message.c_str());
        action->trigger();
        QCOMPARE(errors.size(), 1);
        QCOMPARE(starts.size(), 1);
        QCOMPARE(QFileInfo(starts[0]).fileName(), QStringLiteral("tabletop-ros"));
        const QString planFile = QDir(target).filePath(QStringLiteral("plan.yaml"));
        QVERIFY(QFileInfo(planFile).isFile());
        auto plan = core::readTextFile(planFile.toStdString());
        QVERIFY(plan.has_value());
        // Every file plan.yaml names exists, and the folder holds nothing else.
        const QStringList files =
            QDir(target).entryList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 4);
        for (const QString& f : files) {
            if (f == QStringLiteral("plan.yaml")) continue;
            QVERIFY2(plan->find("\"" + f.toStdString() + "\"") != std::string::npos, qPrintable(f));
        }
        for (const auto& a : result->record.executedPlan)
            QVERIFY2(plan->find(a) != std::string::npos, a.c_str());
        const QString logText = window.logText();
        QVERIFY2(logText.contains(QStringLiteral("plan.yaml")), qPrintable(logText));
        QVERIFY2(logText.contains(QStringLiteral("retimed")), qPrintable(logText)); // gripper
    }

    // 9c. File ▸ Robot: a TIAGo description of the user's replaces the bundled model as one
    // undoable edit (drawn, saved relative to the world, planned with); one the planner cannot
    // move is refused with the joints it lacks and changes nothing.
    void robotMenuSwitchesToTheUsersTiagoAndRefusesOthers() {
        QTemporaryDir dir;
        const QString world = copyWorld(dir, "worlds/tabletop.xml");
        QFile bundledFile(source("assets/tiago/tiago.urdf"));
        QVERIFY(bundledFile.open(QIODevice::ReadOnly));
        const QString bundled = QString::fromUtf8(bundledFile.readAll());
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("robot")));
        auto write = [&](const QString& name, QString text) {
            QFile f(QDir(dir.path()).filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text.toUtf8());
        };
        QString wheels = bundled;
        wheels.replace(QStringLiteral(R"(<joint name="wheel_right_joint" type="fixed">)"),
                       QStringLiteral(R"(<joint name="wheel_right_joint" type="continuous">)"));
        QVERIFY(wheels != bundled);
        write(QStringLiteral("robot/tiago.urdf"), wheels);
        QString hand = bundled;
        hand.replace(QStringLiteral(R"(name="gripper_left_finger_joint")"),
                     QStringLiteral(R"(name="hand_index_joint")"));
        write(QStringLiteral("robot/hey5.urdf"), hand);

        MainWindow window(nullptr, false);
        discardOnClose(window);
        QVERIFY(window.loadWorld(world));
        QStringList errors;
        window.setErrorHandler([&](const QString&, const QString& text) { errors << text; });
        auto* action = window.findChild<QAction*>(QStringLiteral("actionRobot"));
        auto* file = window.findChild<QMenu*>(QStringLiteral("menuFile"));
        QVERIFY(action && file && file->actions().contains(action));
        Document* doc = window.document();
        const robot::RobotModelPtr bundledModel = window.viewport()->robotModel();
        QVERIFY(bundledModel != nullptr);

        QVERIFY(
            !window.setRobotFiles(QDir(dir.path()).filePath(QStringLiteral("robot/hey5.urdf"))));
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors[0].contains(QStringLiteral("gripper_left_finger_joint")),
                 qPrintable(errors[0]));
        QVERIFY(doc->world().robotDescription.empty());
        QVERIFY(!doc->undoStack()->canUndo());

        QVERIFY(
            window.setRobotFiles(QDir(dir.path()).filePath(QStringLiteral("robot/tiago.urdf"))));
        QCOMPARE(errors.size(), 1);
        QCOMPARE(QString::fromStdString(doc->world().robotDescription.urdf),
                 QStringLiteral("robot/tiago.urdf"));
        QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Use robot tiago.urdf"));
        const robot::RobotModelPtr user = window.viewport()->robotModel();
        QVERIFY(user != nullptr && user != bundledModel);
        QCOMPARE(user->nq(), bundledModel->nq());
        // Planned with it (the real backend), and saved as written.
        const auto result = planAndWait(window.planningPanel());
        QVERIFY(result != nullptr);
        QVERIFY2(result->status == tamp::SolveStatus::Solved, result->message.c_str());
        QVERIFY(window.saveWorld(world));
        QFile saved(world);
        QVERIFY(saved.open(QIODevice::ReadOnly));
        QVERIFY(saved.readAll().contains(R"(urdf="robot/tiago.urdf")"));
        // Undo: the bundled TIAGo again.
        doc->undoStack()->undo();
        QVERIFY(doc->world().robotDescription.empty());
        QCOMPARE(window.viewport()->robotModel(), bundledModel);
    }

    // 10. Help: the user guide (the installed docs) and a shortcut sheet.
    void helpHasTheUserGuideAndTheShortcuts() {
        MainWindow window(nullptr, false);
        discardOnClose(window);
        showActive(window);
        auto* help = window.findChild<QMenu*>(QStringLiteral("menuHelp"));
        QVERIFY(help);
        auto* guide = window.findChild<QAction*>(QStringLiteral("actionUserGuide"));
        auto* keys = window.findChild<QAction*>(QStringLiteral("actionShortcuts"));
        QVERIFY(guide && keys);
        QVERIFY(help->actions().contains(guide) && help->actions().contains(keys));
        QVERIFY(QFileInfo(MainWindow::userGuidePath()).isFile());
        guide->trigger();
        auto* dialog = window.findChild<QDialog*>(QStringLiteral("userGuideDialog"));
        QVERIFY(dialog && dialog->isVisible());
        auto* text = dialog->findChild<QTextBrowser*>(QStringLiteral("userGuide"));
        QVERIFY(text->toPlainText().contains(QStringLiteral("tamp-studio user guide")));
        dialog->close();
        keys->trigger();
        auto* sheet = window.findChild<QDialog*>(QStringLiteral("shortcutsDialog"));
        QVERIFY(sheet && sheet->isVisible());
        const QString all = sheet->findChild<QTextBrowser*>()->toPlainText();
        for (const QString& k :
             {QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText),
              QStringLiteral("Ctrl+R"), QStringLiteral("F2"), QStringLiteral("Esc"),
              QStringLiteral("Set Goal")})
            QVERIFY2(all.contains(k), qPrintable(k));
        sheet->close();
    }

    // 11. The start camera frames the scene: the whole robot and every entity are in view.
    void startCameraFramesTheScene() {
        for (const QSize size : {QSize(1280, 800), QSize(1024, 700)}) {
            MainWindow window(nullptr, false);
            discardOnClose(window);
            QVERIFY(window.loadWorld(source("worlds/tabletop.xml")));
            showActive(window, size);
            QTest::qWait(50);
            Viewport* view = window.viewport();
            const robot::RobotModelPtr& robot = view->robotModel();
            QVERIFY(robot != nullptr);
            render::DrawData d;
            render::addRobot(d, *robot,
                             render::startConfiguration(*robot, window.document()->world().robot));
            std::vector<Eigen::Vector3d> points;
            for (const auto& item : d.items)
                points.push_back(item.world_T_shape.translation());
            window.document()->scene().forEach([&](const world::Entity& e) {
                const geometry::Aabb b = window.document()->scene().worldAabb(e.id);
                if (!b.empty()) points.push_back(b.min), points.push_back(b.max);
            });
            const QRect inside = view->rect().adjusted(2, 2, -2, -2);
            for (const auto& p : points) {
                const QPoint q = project(view->camera(), p, view->width(), view->height());
                QVERIFY2(inside.contains(q), qPrintable(QStringLiteral("(%1 %2 %3) at %4,%5")
                                                            .arg(p.x())
                                                            .arg(p.y())
                                                            .arg(p.z())
                                                            .arg(q.x())
                                                            .arg(q.y())));
            }
        }
    }

    // 12. A goal that already holds: said so, nothing to apply.
    void goalThatAlreadyHoldsSaysSo() {
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml", {}));
        Document* doc = window.document();
        // cube1 stands on table-1 already: set that goal with the goal tool's clicks.
        GoalsPanel* goals = window.goalsPanel();
        for (int i = 0; i < 10 && !doc->world().goals.empty(); ++i) {
            auto* list = goals->findChild<QTreeWidget*>(QStringLiteral("goalsList"));
            list->setCurrentItem(list->topLevelItem(0));
            QTest::mouseClick(button(goals, "goalDelete"), Qt::LeftButton);
        }
        QVERIFY(doc->world().goals.empty());
        goals->handleClick(idOf(*doc, "cube1"), Qt::NoModifier);
        goals->handleClick(idOf(*doc, "table-1"), Qt::NoModifier);
        QVERIFY2(goals->lastRefusal().isEmpty(), qPrintable(goals->lastRefusal()));
        QCOMPARE(doc->world().goals.size(), std::size_t(1));
        PlanningPanel* panel = window.planningPanel();
        const int steps = doc->undoStack()->count();
        const auto result = planAndWait(panel);
        QVERIFY(result != nullptr);
        QVERIFY2(result->status == tamp::SolveStatus::Solved, result->message.c_str());
        QVERIFY(result->record.executedPlan.empty());
        auto* status = panel->findChild<QLabel*>(QStringLiteral("planStatus"));
        QVERIFY2(status->text().contains(QStringLiteral("already holds")),
                 qPrintable(status->text()));
        QVERIFY(!button(panel, "applyButton")->isEnabled());
        QVERIFY(!panel->applyResult());
        QCOMPARE(doc->undoStack()->count(), steps); // nothing was applied
    }

    // 13. Malformed XML: what is wrong in words, with the line and the column.
    void malformedXmlIsReportedInWords() {
        QTemporaryDir dir;
        struct Case {
            const char* xml;
            const char* where; ///< ":line:column:" expected in the message
            const char* words;
        };
        const Case cases[] = {
            {"<world version=\"1\">\n  <robot x=\"0 y=\"0\"/>\n</world>\n", ":2:", "attribute"},
            {"<world version=\"1\">\n  <robot x=0/>\n</world>\n", ":2:12:", "quotes"},
            {"<world version=\"1\">\n  <table name=\"t\">\n</world>\n", ":3:1:", "does not match"},
        };
        MainWindow window(nullptr, false);
        discardOnClose(window);
        for (const Case& c : cases) {
            const QString path = dir.filePath(QStringLiteral("bad.xml"));
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
            f.write(c.xml);
            f.close();
            QString shown;
            window.setErrorHandler([&](const QString&, const QString& m) { shown = m; });
            QVERIFY(!window.loadWorld(path));
            QVERIFY2(shown.contains(QStringLiteral("bad.xml") + QString::fromLatin1(c.where)),
                     qPrintable(shown));
            QVERIFY2(shown.contains(QString::fromLatin1(c.words)), qPrintable(shown));
            QVERIFY2(!shown.contains(QStringLiteral("XML_ERROR")) &&
                         !shown.contains(QStringLiteral("ErrorID")),
                     qPrintable(shown));
        }
    }

    // 14. Undo labels name the entity.
    void undoLabelsNameTheEntity() {
        MainWindow window(nullptr, false);
        QVERIFY(openBundled(window, "worlds/tabletop.xml"));
        Document* doc = window.document();
        const Id cube = idOf(*doc, "cube1");
        doc->setSelection({cube});
        window.viewport()->setFocus(Qt::OtherFocusReason);
        QTest::keyClick(window.viewport(), Qt::Key_Right);
        QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Nudge cube1"));
        auto* size = window.findChild<QDoubleSpinBox*>(QStringLiteral("propSize0"));
        QVERIFY(size);
        size->setValue(size->value() + 0.01);
        QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Resize cube1"));
        auto* grasp = window.findChild<QWidget*>(QStringLiteral("propGraspable"));
        QTest::mouseClick(grasp, Qt::LeftButton, {}, QPoint(4, grasp->height() / 2));
        QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Make cube1 not graspable"));
        window.findChild<QAction*>(QStringLiteral("actionDuplicate"))->trigger();
        QCOMPARE(doc->undoStack()->undoText(), QStringLiteral("Duplicate cube1"));
        auto* undo = window.findChild<QAction*>(QStringLiteral("actionUndo"));
        QCOMPARE(undo->text(), QStringLiteral("&Undo Duplicate cube1"));
    }
};

QTEST_MAIN(TestEditorUsability)
#include "test_editor_usability.moc"
