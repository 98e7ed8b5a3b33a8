// SPDX-License-Identifier: Apache-2.0
#include "main_window.h"

#include <cctype>
#include <filesystem>
#include <limits>

#include <QAbstractSpinBox>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTextBrowser>
#include <QTextEdit>
#include <QTime>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoView>
#include <QUrl>
#include <QVBoxLayout>

#include "autosave.h"
#include "commands.h"
#include "core/paths.h"
#include "core/rng.h"
#include "core/version.h"
#include "exports.h"
#include "geometry/mesh_import.h"
#include "goals_panel.h"
#include "planning_panel.h"
#include "properties_panel.h"
#include "recent_files.h"
#include "robot/tiago.h"
#include "scene_tree.h"
#include "tamp/ros_export.h"
#include "tamp/symbolic_state.h"
#include "tamp/world_robot.h"
#include "viewport.h"
#include "world/furniture.h"
#include "world/support.h"

namespace ts::widgets {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

const QString kWorldFilter = QObject::tr("World files (*.xml);;All files (*)");

/// A pose for new furniture: facing the robot like table-1 of the bundled worlds, on the
/// first spot in front of it (then further out and to the sides) whose footprint, with a
/// margin, overlaps no entity and not the robot's base.
geometry::Pose freeFurnitureSpot(const world::Scene& scene, const world::RobotStart& robot,
                                 const world::Entity& furniture) {
    constexpr double kMargin = 0.15;      // free floor kept around the new furniture
    constexpr double kRobotRadius = 0.35; // the base with a little room
    world::Scene trial = scene;
    world::Entity probe = furniture;
    probe.name = "__placement_probe__";
    probe.parent = world::kWorld;
    probe.parentSurface.clear();
    const auto id = trial.add(probe);
    const Eigen::Vector2d forward(std::cos(robot.yaw), std::sin(robot.yaw));
    const Eigen::Vector2d left(-forward.y(), forward.x());
    const Eigen::Vector2d base(robot.x, robot.y);
    auto poseAt = [&](const Eigen::Vector2d& p) {
        return geometry::Pose::fromXyzYaw(p.x(), p.y(), 0.0, robot.yaw);
    };
    if (!id) return poseAt(base + 1.2 * forward);
    (void)trial.setGlobalPose(*id, geometry::Pose::fromXyzYaw(0, 0, 0, robot.yaw));
    const geometry::Aabb own = trial.worldAabb(*id);
    const Eigen::Vector2d half = 0.5 * own.size().head<2>();
    // Half the footprint's extent along the robot's forward and left directions.
    const double alongF = std::abs(forward.x()) * half.x() + std::abs(forward.y()) * half.y();
    const double alongL = std::abs(left.x()) * half.x() + std::abs(left.y()) * half.y();
    auto freeAt = [&](const Eigen::Vector2d& centre) {
        (void)trial.setGlobalPose(*id, poseAt(centre));
        const geometry::Aabb b = trial.worldAabb(*id);
        const Eigen::Vector2d lo = b.min.head<2>().array() - kMargin;
        const Eigen::Vector2d hi = b.max.head<2>().array() + kMargin;
        // The robot's base as a square around its centre.
        if (lo.x() < base.x() + kRobotRadius && hi.x() > base.x() - kRobotRadius &&
            lo.y() < base.y() + kRobotRadius && hi.y() > base.y() - kRobotRadius)
            return false;
        bool clear = true;
        trial.forEach([&](const world::Entity& e) {
            if (!clear || e.id == *id) return;
            const geometry::Aabb o = trial.worldAabb(e.id);
            if (o.empty()) return;
            if (lo.x() < o.max.x() && hi.x() > o.min.x() && lo.y() < o.max.y() &&
                hi.y() > o.min.y())
                clear = false;
        });
        return clear;
    };
    const double near = kRobotRadius + kMargin + 0.2 + alongF;
    for (int ring = 0; ring < 12; ++ring) {
        const double ahead = near + 0.5 * ring;
        for (int side : {0, 1, -1, 2, -2, 3, -3}) {
            const Eigen::Vector2d c =
                base + ahead * forward + side * (2 * alongL + 2 * kMargin + 0.1) * left;
            if (freeAt(c)) return poseAt(c);
        }
    }
    // A crowded floor: beyond everything, in front of the robot.
    const geometry::Aabb all = scene.bounds();
    const double beyond = all.empty() ? near : (all.size().head<2>().norm() + alongF + kMargin);
    return poseAt(base + beyond * forward);
}

bool isWorldFile(const QString& path) {
    return QFileInfo(path).suffix().compare(QStringLiteral("xml"), Qt::CaseInsensitive) == 0;
}

} // namespace

MainWindow::MainWindow(QWidget* parent, bool restore) : QMainWindow(parent) {
    setWindowTitle(QStringLiteral("tamp-studio"));
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks |
                   QMainWindow::AllowNestedDocks);

    doc_ = new Document(this);
    recent_ = new RecentFiles(this);
    autosave_ = new Autosave(doc_, this);
    connect(autosave_, &Autosave::saved, this,
            [this](const QString& path) { log(tr("Autosaved a copy to %1").arg(path)); });
    connect(autosave_, &Autosave::failed, this,
            [this](const QString& msg) { log(tr("Autosave failed: %1").arg(msg), true); });

    viewport_ = new Viewport(doc_, this);
    viewport_->setObjectName(QStringLiteral("viewport"));
    viewport_->setMinimumSize(160, 120);
    setCentralWidget(viewport_);

    buildActions();
    buildDocks();
    buildMenus();
    buildToolbar();

    hoverLabel_ = new QLabel;
    hoverLabel_->setObjectName(QStringLiteral("hoverLabel"));
    cursorLabel_ = new QLabel;
    cursorLabel_->setObjectName(QStringLiteral("cursorLabel"));
    cursorLabel_->setMinimumWidth(220);
    statusBar()->addPermanentWidget(hoverLabel_);
    statusBar()->addPermanentWidget(cursorLabel_);
    statusBar()->showMessage(tr("Ready"));
    connect(viewport_, &Viewport::hovered, this,
            [this](const QString& entity, bool hit, const Eigen::Vector3d& p) {
                hoverLabel_->setText(entity.isEmpty() ? QString() : tr("Hover: %1").arg(entity));
                cursorLabel_->setText(hit ? QStringLiteral("x %1  y %2  z %3 m")
                                                .arg(p.x(), 0, 'f', 3)
                                                .arg(p.y(), 0, 'f', 3)
                                                .arg(p.z(), 0, 'f', 3)
                                          : QString());
            });
    connect(viewport_, &Viewport::setGoalModeLeft, this,
            [this] { actSetGoal_->setChecked(false); });
    connect(viewport_, &Viewport::message, this, [this](const QString& m) {
        statusBar()->showMessage(m, 5000);
        log(m);
    });

    connect(doc_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(doc_, &Document::filePathChanged, this, &MainWindow::updateTitle);
    connect(doc_, &Document::selectionChanged, this, &MainWindow::updateActions);
    connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::updateActions);
    connect(recent_, &RecentFiles::openRequested, this, &MainWindow::openWorld);
    connect(recent_, &RecentFiles::changed, this, [this] { recent_->populate(recentMenu_); });
    recent_->populate(recentMenu_);

    // Undo and redo reach the document wherever the focus is (see eventFilter).
    qApp->installEventFilter(this);

    resize(1280, 800);
    if (restore) restoreSettings();
    layoutRestored_ = restore && QSettings().contains(QStringLiteral("window/state"));
    updateTitle();
    updateActions();
    log(tr("tamp-studio %1 started; viewport: %2")
            .arg(QString::fromUtf8(core::kVersion), viewport_->backendDescription()));
}

MainWindow::~MainWindow() {
    // Tear down in dependency order rather than QObject's child order (the document and the
    // viewport were created before the docks that use them): no more change signals, then
    // the docks (the planning panel stops its worker and unhooks itself from the viewport),
    // then the viewport, and the document last.
    disconnect(doc_, nullptr, nullptr, nullptr);
    disconnect(doc_->undoStack(), &QUndoStack::indexChanged, nullptr, nullptr);
    disconnect(viewport_, nullptr, nullptr, nullptr);
    for (QDockWidget* d : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly))
        delete d;
    delete viewport_;
    viewport_ = nullptr;
}

// ---- construction ----------------------------------------------------------------------

void MainWindow::buildActions() {
    auto make = [this](const QString& text, const char* name, QKeySequence key = {}) {
        auto* a = new QAction(text, this);
        a->setObjectName(QString::fromLatin1(name));
        if (!key.isEmpty()) a->setShortcut(key);
        addAction(a);
        return a;
    };
    actNew_ = make(tr("&New"), "actionNew", QKeySequence::New);
    connect(actNew_, &QAction::triggered, this,
            [this] { newFromTemplate(QStringLiteral("empty")); });
    actOpen_ = make(tr("&Open…"), "actionOpen", QKeySequence::Open);
    connect(actOpen_, &QAction::triggered, this, &MainWindow::openDialog);
    actSave_ = make(tr("&Save"), "actionSave", QKeySequence::Save);
    connect(actSave_, &QAction::triggered, this, &MainWindow::save);
    actSaveAs_ = make(tr("Save &As…"), "actionSaveAs", QKeySequence::SaveAs);
    connect(actSaveAs_, &QAction::triggered, this, &MainWindow::saveAs);
    actRevert_ = make(tr("&Revert"), "actionRevert");
    connect(actRevert_, &QAction::triggered, this, &MainWindow::revert);
    actImport_ = make(tr("&Import Mesh…"), "actionImportMesh", QKeySequence(tr("Ctrl+I")));
    connect(actImport_, &QAction::triggered, this, &MainWindow::importMeshDialog);
    actQuit_ = make(tr("&Quit"), "actionQuit", QKeySequence::Quit);
    connect(actQuit_, &QAction::triggered, this, &QWidget::close);

    actUndo_ = make(tr("&Undo"), "actionUndo", QKeySequence::Undo);
    connect(actUndo_, &QAction::triggered, this, &MainWindow::undo);
    actRedo_ = make(tr("&Redo"), "actionRedo");
    actRedo_->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
    connect(actRedo_, &QAction::triggered, this, &MainWindow::redo);
    actCut_ = make(tr("Cu&t"), "actionCut", QKeySequence::Cut);
    connect(actCut_, &QAction::triggered, this, &MainWindow::cutSelection);
    actCopy_ = make(tr("&Copy"), "actionCopy", QKeySequence::Copy);
    connect(actCopy_, &QAction::triggered, this, &MainWindow::copySelection);
    actPaste_ = make(tr("&Paste"), "actionPaste", QKeySequence::Paste);
    connect(actPaste_, &QAction::triggered, this, &MainWindow::paste);
    actDuplicate_ = make(tr("D&uplicate"), "actionDuplicate", QKeySequence(tr("Ctrl+D")));
    connect(actDuplicate_, &QAction::triggered, this, &MainWindow::duplicateSelection);
    actDelete_ = make(tr("&Delete"), "actionDelete", QKeySequence::Delete);
    connect(actDelete_, &QAction::triggered, this, &MainWindow::deleteSelection);
    actRename_ = make(tr("Re&name"), "actionRename", QKeySequence(Qt::Key_F2));
    connect(actRename_, &QAction::triggered, this, [this] {
        const auto sel = doc_->selection();
        if (sel.isEmpty()) return;
        if (QTreeWidgetItem* row = tree_->itemFor(sel.front())) {
            tree_->setCurrentItem(row);
            tree_->editItem(row, 0);
        }
    });
    actSelectAll_ = make(tr("Select &All"), "actionSelectAll", QKeySequence::SelectAll);
    connect(actSelectAll_, &QAction::triggered, this, &MainWindow::selectAll);

    actFit_ = make(tr("&Fit to Scene"), "actionFit", QKeySequence(Qt::Key_F));
    actFit_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(actFit_, &QAction::triggered, viewport_, &Viewport::fitToScene);
    actSetGoal_ = make(tr("Set &Goal"), "actionSetGoal", QKeySequence(tr("G")));
    actSetGoal_->setCheckable(true);
    actSetGoal_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(actSetGoal_, &QAction::toggled, this, [this](bool on) {
        if (auto* b = goals_->findChild<QPushButton*>(QStringLiteral("setGoalButton"));
            b && b->isChecked() != on)
            b->setChecked(on);
    });
    // Esc ends set-goal mode wherever the focus is (enabled only in that mode, so Esc keeps
    // its usual meaning elsewhere); the 3-D view handles Esc itself as well.
    actEndGoal_ = make(tr("&End Set-Goal Mode"), "actionEndSetGoal", QKeySequence(Qt::Key_Escape));
    actEndGoal_->setEnabled(false);
    connect(actEndGoal_, &QAction::triggered, this, [this] { actSetGoal_->setChecked(false); });
    actPlan_ = make(tr("&Plan"), "actionPlan", QKeySequence(tr("Ctrl+R")));
    connect(actPlan_, &QAction::triggered, this, [this] { planning_->plan(); });
    actCancel_ = make(tr("&Cancel Planning"), "actionCancelPlan", QKeySequence(tr("Ctrl+.")));
    actCancel_->setEnabled(false);
    connect(actCancel_, &QAction::triggered, this, [this] { planning_->cancel(); });
    actSettings_ = make(tr("Planner &Settings…"), "actionPlannerSettings");
    connect(actSettings_, &QAction::triggered, this, &MainWindow::plannerSettingsDialog);
    actGridSnap_ = make(tr("Snap to &Grid"), "actionGridSnap", QKeySequence(tr("Ctrl+G")));
    actGridSnap_->setCheckable(true);
    connect(actGridSnap_, &QAction::toggled, viewport_, &Viewport::setGridSnap);
}

QDockWidget* MainWindow::addDock(const QString& title, const QString& objectName, QWidget* content,
                                 Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    // Scrollable, so small windows (and --screenshot --size 640x480) still fit every dock.
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(content);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    return dock;
}

void MainWindow::buildDocks() {
    tree_ = new SceneTree(doc_);
    connect(tree_, &SceneTree::reparentRequested, this, &MainWindow::reparent);
    connect(tree_, &SceneTree::renameRequested, this, [this](quint32 id, const QString& name) {
        if (name.isEmpty() || doc_->scene().find(name.toStdString())) {
            error(tr("Rename"), name.isEmpty() ? tr("A name cannot be empty.")
                                               : tr("The name “%1” is already used.").arg(name));
            emit doc_->structureChanged();
            return;
        }
        doc_->undoStack()->push(new RenameCommand(doc_, id, name));
    });
    QDockWidget* treeDock =
        addDock(tr("Scene"), QStringLiteral("dockScene"), tree_, Qt::LeftDockWidgetArea);

    // Palette: one button per thing to add.
    auto* palette = new QWidget;
    palette->setObjectName(QStringLiteral("palette"));
    auto* grid = new QGridLayout(palette);
    struct Entry {
        QString label;
        const char* name;
        Primitive kind;
    };
    const Entry entries[] = {{tr("Table"), "paletteTable", Primitive::Table},
                             {tr("Shelf"), "paletteShelf", Primitive::Shelf},
                             {tr("Box"), "paletteBox", Primitive::Box},
                             {tr("Cylinder"), "paletteCylinder", Primitive::Cylinder},
                             {tr("Sphere"), "paletteSphere", Primitive::Sphere}};
    int n = 0;
    for (const Entry& e : entries) {
        auto* b = new QToolButton;
        b->setText(e.label);
        b->setObjectName(QString::fromLatin1(e.name));
        b->setToolTip(tr("Add a %1 (on the selected furniture, if any)").arg(e.label.toLower()));
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        const Primitive kind = e.kind;
        connect(b, &QToolButton::clicked, this, [this, kind] { addPrimitive(kind); });
        grid->addWidget(b, n / 3, n % 3);
        ++n;
    }
    auto* meshButton = new QToolButton;
    meshButton->setDefaultAction(actImport_);
    meshButton->setText(tr("Mesh…"));
    meshButton->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    grid->addWidget(meshButton, n / 3, n % 3);
    grid->setRowStretch(3, 1);
    QDockWidget* paletteDock =
        addDock(tr("Palette"), QStringLiteral("dockPalette"), palette, Qt::LeftDockWidgetArea);
    splitDockWidget(treeDock, paletteDock, Qt::Vertical);

    properties_ = new PropertiesPanel(doc_);
    connect(properties_, &PropertiesPanel::errorOccurred, this,
            [this](const QString& m) { error(tr("Properties"), m); });
    QDockWidget* propDock = addDock(tr("Properties"), QStringLiteral("dockProperties"), properties_,
                                    Qt::RightDockWidgetArea);

    history_ = new QUndoView(doc_->undoStack());
    history_->setObjectName(QStringLiteral("undoHistory"));
    history_->setEmptyLabel(tr("<original world>"));
    QDockWidget* historyDock =
        addDock(tr("History"), QStringLiteral("dockHistory"), history_, Qt::RightDockWidgetArea);
    tabifyDockWidget(propDock, historyDock);
    propDock->raise();

    goals_ = new GoalsPanel(doc_);
    connect(goals_, &GoalsPanel::setGoalModeRequested, this, [this](bool on) {
        viewport_->setMode(on ? Viewport::Mode::SetGoal : Viewport::Mode::Edit);
        if (actSetGoal_->isChecked() != on) actSetGoal_->setChecked(on);
        actEndGoal_->setEnabled(on);
        statusBar()->showMessage(
            on ? tr("Set goal: click the item(s), then a table or shelf board. Esc ends.")
               : tr("Edit mode"),
            5000);
    });
    connect(goals_, &GoalsPanel::refused, this, [this](const QString& why) {
        statusBar()->showMessage(tr("Goal refused: %1").arg(why), 8000);
        log(tr("Goal refused: %1").arg(why), true);
    });
    connect(goals_, &GoalsPanel::status, this, [this](const QString& m) {
        statusBar()->showMessage(m, 5000);
        log(m);
    });
    connect(viewport_, &Viewport::goalClicked, this,
            [this](quint32 id, const Eigen::Vector3d& point, Qt::KeyboardModifiers mods) {
                goals_->handleClick(id, mods, point);
            });
    QDockWidget* goalsDock =
        addDock(tr("Goals"), QStringLiteral("dockGoals"), goals_, Qt::RightDockWidgetArea);
    tabifyDockWidget(propDock, goalsDock);
    propDock->raise();

    planning_ = new PlanningPanel(doc_, viewport_);
    connect(planning_, &PlanningPanel::message, this,
            [this](const QString& m, bool warning) { log(m, warning); });
    connect(planning_, &PlanningPanel::runningChanged, this, [this](bool running) {
        actPlan_->setEnabled(!running);
        actCancel_->setEnabled(running);
        statusBar()->showMessage(
            running ? tr("Planning in the background…") : tr("Planning finished"), 4000);
    });
    connect(planning_, &PlanningPanel::resultAvailable, this, [this](bool) { updateActions(); });
    QDockWidget* planDock = addDock(tr("Planning"), QStringLiteral("dockPlanning"), planning_,
                                    Qt::BottomDockWidgetArea);

    log_ = new QPlainTextEdit;
    log_->setObjectName(QStringLiteral("log"));
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(5000);
    QDockWidget* logDock =
        addDock(tr("Log"), QStringLiteral("dockLog"), log_, Qt::BottomDockWidgetArea);
    logDock->setMinimumHeight(80);
    tabifyDockWidget(planDock, logDock);
    planDock->raise();
    // The 3-D view gets at least half the window in each direction by default (applied
    // once the layout exists): the side docks share at most 45 % of the width, the planning
    // dock about a third of the height, less on short screens.
    defaultLayout_ = [this, treeDock, propDock, planDock, paletteDock] {
        const int w = width(), h = height();
        resizeDocks({treeDock, propDock},
                    {std::min(270, w * 21 / 100), std::min(300, w * 24 / 100)}, Qt::Horizontal);
        int chrome = menuBar()->sizeHint().height() + statusBar()->sizeHint().height();
        if (auto* bar = findChild<QToolBar*>(QStringLiteral("toolbarMain")))
            chrome += bar->sizeHint().height();
        const int room = h - chrome - h / 2 - 16; // what the view can give up and keep half
        resizeDocks({planDock}, {std::clamp(h * 36 / 100, 120, std::max(120, room))}, Qt::Vertical);
        resizeDocks({treeDock, paletteDock}, {h / 2, 110}, Qt::Vertical);
    };
    // Collapsing the planning dock gives its height to the view; expanding restores it.
    connect(planning_, &PlanningPanel::collapsedChanged, this, [this, planDock](bool collapsed) {
        if (collapsed) {
            // The dock's frame and title plus what the panel needs without its tabs.
            const int frame = planDock->height() - planDock->widget()->height();
            const int low = frame + planning_->minimumSizeHint().height() + 2;
            if (planDock->height() > low + 40) expandedPlanningHeight_ = planDock->height();
            planDock->setMaximumHeight(low);
            resizeDocks({planDock}, {low}, Qt::Vertical);
        } else {
            planDock->setMaximumHeight(QWIDGETSIZE_MAX);
            const int target = std::max(expandedPlanningHeight_, 200);
            resizeDocks({planDock}, {target}, Qt::Vertical);
            // resizeDocks() sizes the dock area, which also holds the tab bar of the docks
            // tabbed with it: correct by what the dock itself got, once laid out.
            QTimer::singleShot(0, this, [this, planDock, target] {
                if (const int got = planDock->height(); got != target && got > 0)
                    resizeDocks({planDock}, {2 * target - got}, Qt::Vertical);
            });
        }
    });
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    QMenu* fromTemplate = file->addMenu(tr("New from &Template"));
    fromTemplate->setObjectName(QStringLiteral("menuTemplates"));
    file->insertAction(fromTemplate->menuAction(), actNew_);
    for (const auto& [label, name] : {std::pair{tr("&Empty"), QStringLiteral("empty")},
                                      std::pair{tr("&Tabletop"), QStringLiteral("tabletop")},
                                      std::pair{tr("&Shelf"), QStringLiteral("shelf")},
                                      std::pair{tr("&Library"), QStringLiteral("library")}}) {
        QAction* a = fromTemplate->addAction(label);
        a->setObjectName(QStringLiteral("template_") + name);
        connect(a, &QAction::triggered, this, [this, n = name] { newFromTemplate(n); });
    }
    file->addAction(actOpen_);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->setObjectName(QStringLiteral("menuRecent"));
    file->addSeparator();
    file->addAction(actSave_);
    file->addAction(actSaveAs_);
    file->addAction(actRevert_);
    file->addSeparator();
    file->addAction(actImport_);
    QAction* robotAction = file->addAction(tr("&Robot…"));
    robotAction->setObjectName(QStringLiteral("actionRobot"));
    robotAction->setStatusTip(tr("Plan for your own TIAGo description (URDF and SRDF)"));
    connect(robotAction, &QAction::triggered, this, &MainWindow::robotDialog);
    exportMenu_ = file->addMenu(tr("&Export"));
    exportMenu_->setObjectName(QStringLiteral("menuExport"));
    QAction* png = exportMenu_->addAction(tr("Viewport as &PNG…"));
    png->setObjectName(QStringLiteral("actionExportPng"));
    connect(png, &QAction::triggered, this, &MainWindow::exportPng);
    for (auto [label, name, kind] :
         {std::tuple{tr("PDDL of the current state…"), "actionExportPddl", 0},
          std::tuple{tr("PDDL of the selected iteration…"), "actionExportIterationPddl", 1},
          std::tuple{tr("Plan (IPC format)…"), "actionExportPlan", 2},
          std::tuple{tr("Execution record (JSON)…"), "actionExportRecord", 3},
          std::tuple{tr("ROS trajectories (folder)…"), "actionExportRos", 4}}) {
        QAction* a = exportMenu_->addAction(label);
        a->setObjectName(QString::fromLatin1(name));
        connect(a, &QAction::triggered, this, [this, k = kind] { exportDialog(k); });
    }
    file->addSeparator();
    file->addAction(actQuit_);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("menuEdit"));
    edit->addAction(actUndo_);
    edit->addAction(actRedo_);
    edit->addSeparator();
    edit->addAction(actCut_);
    edit->addAction(actCopy_);
    edit->addAction(actPaste_);
    edit->addAction(actDuplicate_);
    edit->addAction(actDelete_);
    edit->addAction(actRename_);
    edit->addSeparator();
    edit->addAction(actSelectAll_);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("menuView"));
    view->addAction(actFit_);
    QMenu* named = view->addMenu(tr("&Named Views"));
    int key = Qt::Key_1;
    for (auto [label, v] : {std::pair{tr("&Isometric"), render::NamedView::Iso},
                            std::pair{tr("&Top"), render::NamedView::Top},
                            std::pair{tr("&Front"), render::NamedView::Front},
                            std::pair{tr("&Side"), render::NamedView::Side}}) {
        QAction* a = named->addAction(label);
        a->setShortcut(QKeySequence(Qt::ALT | Qt::Key(key++)));
        connect(a, &QAction::triggered, this, [this, v] { viewport_->setNamedView(v); });
    }
    view->addAction(actGridSnap_);
    QAction* showCollision = view->addAction(tr("Show &Paths"));
    showCollision->setCheckable(true);
    showCollision->setChecked(true);
    connect(showCollision, &QAction::toggled, viewport_, &Viewport::setShowPaths);
    view->addSeparator();
    docksMenu_ = view->addMenu(tr("&Docks"));
    for (QDockWidget* d : findChildren<QDockWidget*>())
        docksMenu_->addAction(d->toggleViewAction());

    QMenu* plan = menuBar()->addMenu(tr("&Plan"));
    plan->setObjectName(QStringLiteral("menuPlan"));
    plan->addAction(actSetGoal_);
    plan->addAction(actEndGoal_);
    plan->addSeparator();
    plan->addAction(actPlan_);
    plan->addAction(actCancel_);
    plan->addSeparator();
    plan->addAction(actSettings_);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("menuHelp"));
    QAction* guide = help->addAction(tr("&User Guide"), this, &MainWindow::showUserGuide);
    guide->setObjectName(QStringLiteral("actionUserGuide"));
    guide->setShortcut(QKeySequence::HelpContents);
    addAction(guide);
    QAction* keys = help->addAction(tr("&Keyboard Shortcuts"), this, &MainWindow::showShortcuts);
    keys->setObjectName(QStringLiteral("actionShortcuts"));
    keys->setShortcut(QKeySequence(tr("Ctrl+/")));
    addAction(keys);
    help->addSeparator();
    QAction* about = help->addAction(tr("&About tamp-studio"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
}

void MainWindow::buildToolbar() {
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("toolbarMain"));
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->addAction(actOpen_);
    bar->addAction(actSave_);
    bar->addSeparator();
    bar->addAction(actUndo_);
    bar->addAction(actRedo_);
    bar->addSeparator();
    bar->addAction(actFit_);
    bar->addSeparator();
    bar->addAction(actSetGoal_);
    bar->addAction(actPlan_);
    bar->addAction(actCancel_);
}

// ---- settings ------------------------------------------------------------------------

void MainWindow::restoreSettings() {
    const QSettings s;
    if (s.contains(QStringLiteral("window/geometry")))
        restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    // The dock sizes are restored at the first show, when the window has its restored size:
    // restored earlier, they are fitted into the default size and come back distorted.
    pendingState_ = s.value(QStringLiteral("window/state")).toByteArray();
    expandedPlanningHeight_ = s.value(QStringLiteral("window/planningHeight"), 0).toInt();
    pendingCollapsed_ = s.value(QStringLiteral("window/planningCollapsed"), false).toBool();
    actGridSnap_->setChecked(s.value(QStringLiteral("view/gridSnap"), false).toBool());
}

void MainWindow::saveSettings() const {
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("window/planningCollapsed"), planning_->collapsed());
    s.setValue(QStringLiteral("window/planningHeight"), expandedPlanningHeight_);
    s.setValue(QStringLiteral("view/gridSnap"), actGridSnap_->isChecked());
}

void MainWindow::rememberFolder(const QString& path) {
    QSettings().setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
}

QString MainWindow::lastFolder() const {
    const QString f = QSettings().value(QStringLiteral("lastFolder")).toString();
    if (!f.isEmpty() && QFileInfo(f).isDir()) return f;
    const std::string worlds = core::findDataFile("worlds");
    return worlds.empty() ? QDir::homePath() : qs(worlds);
}

// ---- state display -------------------------------------------------------------------

void MainWindow::updateTitle() {
    setWindowTitle(QStringLiteral("%1[*] — tamp-studio").arg(doc_->displayName()));
    setWindowModified(doc_->isModified());
    actRevert_->setEnabled(!doc_->filePath().isEmpty() && doc_->isModified());
}

void MainWindow::updateActions() {
    const bool any = !doc_->selection().isEmpty();
    bool entity = false;
    for (Id id : doc_->selection())
        entity |= id != kRobotId;
    actUndo_->setEnabled(doc_->undoStack()->canUndo());
    actRedo_->setEnabled(doc_->undoStack()->canRedo());
    actUndo_->setText(doc_->undoStack()->canUndo()
                          ? tr("&Undo %1").arg(doc_->undoStack()->undoText())
                          : tr("&Undo"));
    actRedo_->setText(doc_->undoStack()->canRedo()
                          ? tr("&Redo %1").arg(doc_->undoStack()->redoText())
                          : tr("&Redo"));
    actCut_->setEnabled(entity);
    actCopy_->setEnabled(entity);
    actDuplicate_->setEnabled(entity);
    actDelete_->setEnabled(entity);
    actRename_->setEnabled(any && entity);
    actPaste_->setEnabled(!clipboard_.empty());
    actRevert_->setEnabled(!doc_->filePath().isEmpty() && doc_->isModified());
}

void MainWindow::log(const QString& line, bool warning) {
    const QString text = QStringLiteral("%1  %2%3")
                             .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")),
                                  warning ? tr("warning: ") : QString(), line);
    QPointer<QPlainTextEdit> target = log_;
    QMetaObject::invokeMethod(
        this,
        [target, text] {
            if (target) target->appendPlainText(text);
        },
        Qt::AutoConnection);
}

QString MainWindow::logText() const {
    return log_->toPlainText();
}

void MainWindow::error(const QString& title, const QString& text) {
    log(text, true);
    if (showError_) {
        showError_(title, text);
        return;
    }
    QMessageBox::warning(this, title, text);
}

QMessageBox::StandardButton MainWindow::question(const QString& title, const QString& text,
                                                 QMessageBox::StandardButtons buttons) {
    if (ask_) return ask_(title, text, buttons);
    return QMessageBox::question(this, title, text, buttons);
}

// ---- files ---------------------------------------------------------------------------

bool MainWindow::maybeSave() {
    if (!doc_->isModified()) return true;
    const auto answer =
        question(tr("Unsaved changes"),
                 tr("“%1” has unsaved changes. Save them before closing?").arg(doc_->displayName()),
                 QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

bool MainWindow::openWorld(const QString& path) {
    if (!maybeSave()) return false;
    return loadWorld(path);
}

bool MainWindow::loadWorld(const QString& path) {
    const QFileInfo info(path);
    if (!info.isFile()) {
        error(tr("Open world"),
              info.isDir() ? tr("Cannot open “%1”: it is a folder, not a world file.").arg(path)
              : info.exists() ? tr("Cannot open “%1”: not a regular file.").arg(path)
                              : tr("Cannot open “%1”: no such file.").arg(path));
        recent_->remove(path);
        return false;
    }
    try {
        if (auto st = doc_->load(info.absoluteFilePath()); !st) {
            error(tr("Open world"),
                  tr("Cannot open “%1”:\n%2").arg(info.fileName(), qs(st.error().format())));
            return false;
        }
    } catch (const std::exception& e) {
        error(tr("Open world"),
              tr("Cannot open “%1”: %2").arg(info.fileName(), QString::fromUtf8(e.what())));
        return false;
    }
    autosave_->removeFile();
    recent_->add(info.absoluteFilePath());
    rememberFolder(info.absoluteFilePath());
    for (const auto& w : doc_->world().warnings)
        log(qs(w.format()), true);
    log(tr("Opened %1 (%n entities)", nullptr, int(doc_->scene().size()))
            .arg(info.absoluteFilePath()));
    viewport_->fitToScene();
    return true;
}

bool MainWindow::saveWorld(const QString& path) {
    if (auto st = doc_->save(path); !st) {
        error(tr("Save world"), tr("Cannot save “%1”:\n%2").arg(path, qs(st.error().format())));
        return false;
    }
    QStringList unsaved;
    (void)doc_->plannableGoals(&unsaved);
    for (const QString& why : unsaved)
        log(tr("%1. Not written; the goal is saved without it.").arg(why), true);
    autosave_->removeFile();
    recent_->add(doc_->filePath());
    rememberFolder(doc_->filePath());
    log(tr("Saved %1").arg(doc_->filePath()));
    statusBar()->showMessage(tr("Saved %1").arg(doc_->displayName()), 3000);
    return true;
}

bool MainWindow::save() {
    if (doc_->filePath().isEmpty()) return saveAs();
    return saveWorld(doc_->filePath());
}

bool MainWindow::saveAs() {
    QString start = doc_->filePath().isEmpty()
                        ? QDir(lastFolder()).filePath(QStringLiteral("world.xml"))
                        : doc_->filePath();
    QString path = QFileDialog::getSaveFileName(this, tr("Save world as"), start, kWorldFilter);
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".xml");
    return saveWorld(path);
}

void MainWindow::revert() {
    if (doc_->filePath().isEmpty() || !doc_->isModified()) return;
    if (question(tr("Revert"),
                 tr("Discard every change since “%1” was saved?").arg(doc_->displayName()),
                 QMessageBox::Yes | QMessageBox::No) != QMessageBox::Yes)
        return;
    loadWorld(doc_->filePath());
}

void MainWindow::openDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open world"), lastFolder(), kWorldFilter);
    if (!path.isEmpty()) openWorld(path);
}

bool MainWindow::newFromTemplate(const QString& name) {
    if (!maybeSave()) return false;
    world::WorldDocument world;
    if (name != QStringLiteral("empty")) {
        const std::string file = core::findDataFile("worlds/" + name.toStdString() + ".xml");
        if (file.empty()) {
            error(tr("New world"),
                  tr("The template “%1” is not installed (worlds/%1.xml).").arg(name));
            return false;
        }
        auto loaded = world::loadWorld(file);
        if (!loaded) {
            error(
                tr("New world"),
                tr("The template “%1” does not load:\n%2").arg(name, qs(loaded.error().format())));
            return false;
        }
        world = std::move(*loaded);
    }
    world.warnings.clear();
    doc_->reset(std::move(world), QString());
    autosave_->removeFile();
    log(tr("New world from template “%1”").arg(name));
    viewport_->fitToScene();
    return true;
}

bool MainWindow::offerRecovery() {
    const auto candidates = Autosave::pendingRecoveries();
    if (candidates.isEmpty()) return false;
    const RecoveryCandidate& c = candidates.front();
    const QString what =
        c.originalPath.isEmpty() ? tr("an untitled world") : QFileInfo(c.originalPath).fileName();
    const auto answer =
        question(tr("Recover unsaved work"),
                 tr("tamp-studio did not exit cleanly. An autosaved copy of %1 from %2 exists.\n"
                    "Recover it?")
                     .arg(what, c.written.toLocalTime().toString(Qt::TextDate)),
                 QMessageBox::Yes | QMessageBox::No);
    bool recovered = false;
    if (answer == QMessageBox::Yes) {
        auto loaded = world::loadWorld(c.autosavePath.toStdString());
        if (!loaded) {
            error(tr("Recover"),
                  tr("The autosaved copy does not load:\n%1").arg(qs(loaded.error().format())));
        } else {
            loaded->warnings.clear();
            doc_->reset(std::move(*loaded), c.originalPath, /*modified=*/true);
            log(tr("Recovered the autosave of %1").arg(what));
            viewport_->fitToScene();
            recovered = true;
        }
    }
    for (const auto& cand : candidates)
        Autosave::discard(cand);
    return recovered;
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (!shownOnce_) {
        shownOnce_ = true;
        if (layoutRestored_ && restoreState(pendingState_)) {
            if (pendingCollapsed_) planning_->setCollapsed(true);
        } else if (defaultLayout_) {
            defaultLayout_();
        }
        pendingState_.clear();
    }
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    saveSettings();
    autosave_->removeFile();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasUrls()) {
        for (const QUrl& url : event->mimeData()->urls()) {
            if (url.isLocalFile() && (isWorldFile(url.toLocalFile()) ||
                                      geometry::isSupportedMeshExtension(
                                          QFileInfo(url.toLocalFile()).suffix().toStdString()))) {
                event->acceptProposedAction();
                return;
            }
        }
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls()) {
        if (!url.isLocalFile()) continue;
        const QString path = url.toLocalFile();
        if (isWorldFile(path)) {
            event->acceptProposedAction();
            openWorld(path);
            return;
        }
        if (geometry::isSupportedMeshExtension(QFileInfo(path).suffix().toStdString())) {
            event->acceptProposedAction();
            importMesh(path);
            return;
        }
    }
}

QString MainWindow::documentFolder() const {
    if (!doc_->filePath().isEmpty()) {
        const QString dir = QFileInfo(doc_->filePath()).absolutePath();
        if (QFileInfo(dir).isDir()) return dir;
    }
    return lastFolder();
}

QString MainWindow::saveFileName(const QString& title, const QString& fileName,
                                 const QString& filter) {
    const QString start = QDir(documentFolder()).filePath(fileName);
    if (saveFile_) return saveFile_(title, start, filter);
    return QFileDialog::getSaveFileName(this, title, start, filter);
}

void MainWindow::exportPng() {
    const QString base = doc_->filePath().isEmpty()
                             ? QStringLiteral("view")
                             : QFileInfo(doc_->filePath()).completeBaseName();
    const QString path = saveFileName(tr("Export viewport"), base + QStringLiteral("-view.png"),
                                      tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    const QImage img = viewport_->renderImage(viewport_->size());
    if (img.isNull() || !img.save(path, "PNG"))
        error(tr("Export"), tr("Cannot write “%1”.").arg(path));
    else
        log(tr("Exported the viewport to %1").arg(path));
}

void MainWindow::exportDialog(int kind) {
    const auto result = planning_->resultStale() ? nullptr : planning_->result();
    const QString base = doc_->filePath().isEmpty()
                             ? QStringLiteral("world")
                             : QFileInfo(doc_->filePath()).completeBaseName();
    try {
        if (kind == 0 || kind == 1) {
            core::Result<PddlPair> pddl = core::fail(core::badInput("nothing to export"));
            QString name = base + QStringLiteral(".pddl");
            if (kind == 0) {
                // The first iteration of a run on this very world is exactly what the planner saw.
                if (result && !result->record.iterations.empty() && !doc_->undoStack()->canUndo() &&
                    result->record.world == doc_->filePath().toStdString())
                    pddl = iterationPddl(result->record, 0);
                else
                    pddl = currentStatePddl(doc_->snapshot(), tamp::pddlName(base.toStdString()));
            } else {
                if (!result) {
                    error(tr("Export"), planning_->resultStale()
                                            ? tr("The plan is out of date: plan again first.")
                                            : tr("Plan first: the timeline is empty."));
                    return;
                }
                const int index = std::max(0, planning_->selectedIteration());
                pddl = iterationPddl(result->record, index);
                // Its own name: it must not overwrite the current-state export.
                name = QStringLiteral("%1-iteration-%2.pddl").arg(base).arg(index + 1);
            }
            if (!pddl) {
                error(tr("Export PDDL"), qs(pddl.error().format()));
                return;
            }
            const QString path =
                saveFileName(kind == 0 ? tr("Export PDDL problem of the current state")
                                       : tr("Export PDDL problem of the iteration"),
                             name, tr("PDDL (*.pddl)"));
            if (path.isEmpty()) return;
            auto written = writePddl(*pddl, path.toStdString());
            if (!written)
                error(tr("Export PDDL"), qs(written.error().format()));
            else
                log(tr("Exported %1 and %2").arg(path, qs(*written)));
            return;
        }
        if (!result) {
            error(tr("Export"), planning_->resultStale()
                                    ? tr("The plan is out of date: plan again first.")
                                    : tr("Plan first: there is no result to export."));
            return;
        }
        if (kind == 4) {
            exportRos(result->record, base);
            return;
        }
        const bool plan = kind == 2;
        const QString path =
            saveFileName(plan ? tr("Export plan") : tr("Export execution record"),
                         base + (plan ? QStringLiteral(".plan") : QStringLiteral("-record.json")),
                         plan ? tr("Plans (*.plan *.txt)") : tr("JSON (*.json)"));
        if (path.isEmpty()) return;
        const auto st = plan ? writePlan(result->record, path.toStdString())
                             : result->record.write(path.toStdString());
        if (!st)
            error(tr("Export"), qs(st.error().format()));
        else
            log(tr("Exported %1").arg(path));
    } catch (const std::exception& e) {
        error(tr("Export"), QString::fromUtf8(e.what()));
    }
}

void MainWindow::exportRos(const tamp::ExecutionRecord& record, const QString& base) {
    // The robot the result was planned for: the world's <robot urdf>, else the bundled TIAGo
    // (docs/ros-replay.md).
    const world::RobotDescription& rd = doc_->world().robotDescription;
    auto model = tamp::worldRobot(rd);
    if (!model) {
        error(tr("Export ROS"), qs(model.error().format()));
        return;
    }
    tamp::RosExportOptions options;
    options.recordName = doc_->filePath().isEmpty() ? std::string("(unsaved world)")
                                                    : doc_->filePath().toStdString();
    options.robotName =
        rd.empty() ? std::string("bundled TIAGo (assets/tiago/tiago.urdf)") : rd.path(rd.urdf);
    auto out = tamp::rosExport(record, **model, options);
    if (!out) {
        error(tr("Export ROS"), qs(out.error().format()));
        return;
    }
    // A folder name: the export creates it (or replaces an earlier export of the same name).
    const QString dir = saveFileName(tr("Export ROS trajectories into a new folder"),
                                     base + QStringLiteral("-ros"), tr("Folders (*)"));
    if (dir.isEmpty()) return;
    if (auto st = tamp::writeRosExport(*out, dir.toStdString()); !st) {
        error(tr("Export ROS"), qs(st.error().format()));
        return;
    }
    for (const auto& w : out->warnings)
        log(tr("ROS export: %1").arg(qs(w)), true);
    log(tr("Exported %1 ROS step(s) to %2 (plan.yaml lists them)")
            .arg(out->steps.size())
            .arg(QDir(dir).filePath(QStringLiteral("plan.yaml"))));
}

bool MainWindow::setRobotFiles(const QString& urdf, const QString& srdf) {
    namespace fs = std::filesystem;
    world::RobotDescription next;
    if (!urdf.isEmpty()) {
        // Relative to the world file's folder, as the world file keeps them.
        const QString folder =
            doc_->filePath().isEmpty() ? QString() : QFileInfo(doc_->filePath()).absolutePath();
        next.baseDir = folder.toStdString();
        auto written = [&](const QString& file) {
            if (file.isEmpty()) return std::string();
            const fs::path abs = fs::path(QFileInfo(file).absoluteFilePath().toStdString());
            if (folder.isEmpty()) return abs.string();
            const fs::path rel = abs.lexically_relative(fs::path(next.baseDir));
            return rel.empty() ? abs.string() : rel.string();
        };
        next.urdf = written(urdf);
        next.srdf = written(srdf);
        next.side = doc_->world().robotDescription.side;
        auto model = tamp::worldRobot(next);
        if (!model) {
            error(tr("Robot"), qs(model.error().format()));
            return false;
        }
    } else if (!srdf.isEmpty()) {
        error(tr("Robot"), tr("An SRDF needs its URDF: the bundled TIAGo has its own groups."));
        return false;
    }
    if (next == doc_->world().robotDescription) return true;
    doc_->undoStack()->push(new RobotDescriptionCommand(doc_, next));
    log(next.empty() ? tr("Robot: the bundled TIAGo")
                     : tr("Robot: %1").arg(qs(next.path(next.urdf))));
    return true;
}

void MainWindow::robotDialog() {
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("robotDialog"));
    dialog.setWindowTitle(tr("Robot"));
    auto* form = new QFormLayout(&dialog);
    const world::RobotDescription& cur = doc_->world().robotDescription;
    auto* intro = new QLabel(tr("The robot the world is planned for. Leave the URDF empty for the "
                                "bundled TIAGo. A description must have TIAGo's torso, arm, "
                                "gripper and head joints (docs/robot-description.md)."));
    intro->setWordWrap(true);
    form->addRow(intro);
    auto fileRow = [&](const QString& label, const std::string& value, const QString& filter) {
        auto* row = new QWidget;
        auto* layout = new QHBoxLayout(row);
        layout->setContentsMargins(0, 0, 0, 0);
        auto* edit = new QLineEdit(qs(value.empty() ? value : cur.path(value)));
        auto* browse = new QPushButton(tr("Browse…"));
        layout->addWidget(edit, 1);
        layout->addWidget(browse);
        connect(browse, &QPushButton::clicked, &dialog, [this, edit, label, filter] {
            const QString start = edit->text().isEmpty() ? lastFolder() : edit->text();
            const QString path = QFileDialog::getOpenFileName(this, label, start, filter);
            if (!path.isEmpty()) edit->setText(path);
        });
        form->addRow(label, row);
        return edit;
    };
    QLineEdit* urdf = fileRow(tr("URDF"), cur.urdf, tr("URDF (*.urdf *.xml);;All files (*)"));
    QLineEdit* srdf = fileRow(tr("SRDF"), cur.srdf, tr("SRDF (*.srdf *.xml);;All files (*)"));
    urdf->setObjectName(QStringLiteral("robotUrdf"));
    srdf->setObjectName(QStringLiteral("robotSrdf"));
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QPushButton* bundled = box->addButton(tr("Bundled TIAGo"), QDialogButtonBox::ResetRole);
    connect(bundled, &QPushButton::clicked, &dialog, [urdf, srdf] {
        urdf->clear();
        srdf->clear();
    });
    connect(box, &QDialogButtonBox::accepted, &dialog, [&] {
        if (setRobotFiles(urdf->text().trimmed(), srdf->text().trimmed())) dialog.accept();
    });
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(box);
    dialog.exec();
}

void MainWindow::plannerSettingsDialog() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Planner settings"));
    auto* form = new QFormLayout(&dialog);
    const world::PlannerSettings cur = doc_->world().planner;
    auto* seed = new QSpinBox;
    seed->setRange(0, std::numeric_limits<int>::max());
    seed->setValue(int(std::min<std::uint64_t>(cur.seed, std::numeric_limits<int>::max())));
    form->addRow(tr("Seed"), seed);
    auto* search = new QComboBox;
    search->addItems({tr("FF (fast, satisficing)"), tr("FF then A* (optimal)")});
    search->setCurrentIndex(cur.optimal ? 1 : 0);
    form->addRow(tr("Task planner"), search);
    auto* budget = new QDoubleSpinBox;
    budget->setRange(1, 3600);
    budget->setSuffix(tr(" s"));
    budget->setValue(cur.timeBudget);
    form->addRow(tr("Time budget"), budget);
    auto* iterations = new QSpinBox;
    iterations->setRange(1, 1000);
    iterations->setValue(cur.maxIterations);
    form->addRow(tr("Max. iterations"), iterations);
    auto* top = new QCheckBox(tr("Top grasps"));
    top->setChecked(cur.topGraspAllowed);
    auto* side = new QCheckBox(tr("Side grasps"));
    side->setChecked(cur.sideGraspAllowed);
    form->addRow(tr("Grasps"), top);
    form->addRow(QString(), side);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(box);
    if (dialog.exec() != QDialog::Accepted) return;
    world::PlannerSettings next = cur;
    next.seed = std::uint64_t(seed->value());
    next.optimal = search->currentIndex() == 1;
    next.timeBudget = budget->value();
    next.maxIterations = iterations->value();
    next.topGraspAllowed = top->isChecked();
    next.sideGraspAllowed = side->isChecked();
    if (!(next == cur)) doc_->undoStack()->push(new PlannerSettingsCommand(doc_, next));
}

// ---- editing -------------------------------------------------------------------------

void MainWindow::undo() {
    doc_->undoStack()->undo();
}
void MainWindow::redo() {
    doc_->undoStack()->redo();
}

void MainWindow::reparent(Id id, Id newParent) {
    const world::Scene& scene = doc_->scene();
    const auto* e = scene.find(toEntityId(id));
    if (e == nullptr) return;
    if (newParent != 0 && scene.isAncestor(toEntityId(id), toEntityId(newParent))) {
        error(tr("Change reference"), tr("%1 cannot rest on its own child.").arg(qs(e->name)));
        return;
    }
    // On furniture, express the pose in the surface the item is above (closest below it).
    std::string surface;
    if (const auto* p = scene.find(toEntityId(newParent)); p && !p->surfaces.empty()) {
        const Eigen::Vector3d c = scene.worldAabb(e->id).centre();
        double best = std::numeric_limits<double>::infinity();
        for (const auto& s : p->surfaces) {
            const auto pose = scene.surfacePose(p->id, s.name);
            if (!pose) continue;
            const Eigen::Vector3d local = pose->inverse() * c;
            const bool inside =
                std::abs(local.x()) <= s.sizeX / 2 && std::abs(local.y()) <= s.sizeY / 2;
            const double d = inside ? std::abs(local.z()) : 1e3 + local.head<2>().norm();
            if (d < best) best = d, surface = s.name;
        }
    }
    if (toId(e->parent) == newParent && e->parentSurface == surface) return;
    doc_->undoStack()->push(new ReparentCommand(doc_, id, newParent, surface));
}

Id MainWindow::addPrimitive(Primitive kind) {
    world::Entity e;
    const world::Scene& scene = doc_->scene();
    const bool furniture = kind == Primitive::Table || kind == Primitive::Shelf;
    core::Result<world::Entity> built = core::fail(core::internalError("unknown primitive"));
    switch (kind) {
    case Primitive::Table:
        built = world::makeTable(doc_->uniqueName("table"), world::TableParams{});
        break;
    case Primitive::Shelf:
        built = world::makeShelf(doc_->uniqueName("shelf"), world::ShelfParams{});
        break;
    case Primitive::Box:
        e.name = doc_->uniqueName("box");
        e.shapes.push_back({geometry::Box{Eigen::Vector3d::Constant(0.05)}, {}, {}});
        e.colour = {0.85, 0.25, 0.2, 1.0};
        built = e;
        break;
    case Primitive::Cylinder:
        e.name = doc_->uniqueName("cylinder");
        e.shapes.push_back({geometry::Cylinder{0.03, 0.12}, {}, {}});
        e.colour = {0.2, 0.45, 0.85, 1.0};
        built = e;
        break;
    case Primitive::Sphere:
        e.name = doc_->uniqueName("sphere");
        e.shapes.push_back({geometry::Sphere{0.04}, {}, {}});
        e.colour = {0.25, 0.7, 0.3, 1.0};
        built = e;
        break;
    }
    if (!built) {
        error(tr("Add"), qs(built.error().format()));
        return 0;
    }
    world::Entity entity = std::move(*built);
    if (!furniture) {
        entity.kind = world::EntityKind::Item;
        entity.graspable = true;
    }
    // Items go onto the selected furniture's first free spot; furniture goes beside the scene.
    const auto sel = doc_->selection();
    const world::Entity* target = sel.size() == 1 ? scene.find(toEntityId(sel.front())) : nullptr;
    if (!furniture && target && !target->surfaces.empty()) {
        core::Rng rng(scene.size() * 7919u + 17u);
        const world::SurfaceRef ref{target->id, target->surfaces.front().name};
        const auto spot = world::sampleFreeSpot(rng, scene, ref, world::footprintOf(entity));
        entity.parent = target->id;
        entity.parentSurface = ref.surface;
        entity.local = spot.value_or(geometry::Pose{});
        entity.local.position.z() = world::restingOffset(entity);
    } else if (furniture) {
        entity.local = freeFurnitureSpot(scene, doc_->world().robot, entity);
    } else {
        const geometry::Aabb b = scene.bounds();
        const double x = b.empty() ? 0.5 : b.max.x() + 0.3;
        entity.local = geometry::Pose::fromXyz(x, 0.0, world::restingOffset(entity));
    }
    QString why;
    QUndoCommand* cmd = makeAddCommand(doc_, {entity}, tr("Add %1").arg(qs(entity.name)), &why);
    if (cmd == nullptr) {
        error(tr("Add"), why);
        return 0;
    }
    doc_->undoStack()->push(cmd);
    const auto id = doc_->scene().idOf(entity.name);
    return id ? toId(*id) : 0;
}

Id MainWindow::importMesh(const QString& path) {
    auto mesh = geometry::importMesh(path.toStdString());
    if (!mesh) {
        error(tr("Import mesh"),
              tr("Cannot import “%1”:\n%2").arg(path, qs(mesh.error().format())));
        return 0;
    }
    std::string stem;
    for (QChar c : QFileInfo(path).completeBaseName().toLower()) {
        const char ch = c.toLatin1();
        stem += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_') ? ch : '_';
    }
    if (stem.empty() || !std::isalpha(static_cast<unsigned char>(stem.front())))
        stem = "mesh_" + stem;
    world::Entity e;
    e.name = doc_->uniqueName(stem);
    e.kind = world::EntityKind::Item;
    const geometry::Aabb box = (*mesh)->bounds();
    e.graspable = box.size().maxCoeff() < 0.25;
    e.colour = {0.75, 0.72, 0.65, 1.0};
    e.shapes.push_back({geometry::Mesh{*mesh, path.toStdString(), 1.0}, {}, {}});
    const geometry::Aabb b = doc_->scene().bounds();
    e.local = geometry::Pose::fromXyz(b.empty() ? 0.5 : b.max.x() + 0.3, 0.0, -box.min.z());
    QString why;
    QUndoCommand* cmd =
        makeAddCommand(doc_, {e}, tr("Import %1").arg(QFileInfo(path).fileName()), &why);
    if (cmd == nullptr) {
        error(tr("Import mesh"), why);
        return 0;
    }
    doc_->undoStack()->push(cmd);
    log(tr("Imported %1: %2 triangles").arg(path).arg((*mesh)->triangles.size()));
    const auto id = doc_->scene().idOf(e.name);
    return id ? toId(*id) : 0;
}

void MainWindow::importMeshDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import mesh"), lastFolder(),
        tr("Meshes (*.stl *.obj *.dae *.gltf *.glb *.ply);;All files (*)"));
    if (!path.isEmpty()) {
        rememberFolder(path);
        importMesh(path);
    }
}

void MainWindow::deleteSelection() {
    QString why;
    QUndoCommand* cmd = makeDeleteCommand(doc_, doc_->selection(), &why);
    if (!cmd) return;
    const QString text = cmd->text(); // says which goals go with the entities
    doc_->undoStack()->push(cmd);
    statusBar()->showMessage(text, 5000);
}

void MainWindow::copySelection() {
    clipboard_ = copyEntities(*doc_, doc_->selection());
    pasteCount_ = 0;
    updateActions();
    if (!clipboard_.empty())
        statusBar()->showMessage(tr("Copied %n entities", nullptr, int(clipboard_.size())), 3000);
}

void MainWindow::cutSelection() {
    copySelection();
    if (clipboard_.empty()) return;
    QString why;
    if (QUndoCommand* cmd = makeDeleteCommand(doc_, doc_->selection(), &why)) {
        cmd->setText(tr("Cut %1").arg(selectionName()));
        doc_->undoStack()->push(cmd);
    }
}

void MainWindow::paste() {
    if (clipboard_.empty()) return;
    ++pasteCount_;
    QString why;
    const QString what = clipboard_.size() == 1
                             ? qs(clipboard_.front().name)
                             : tr("%n entities", nullptr, int(clipboard_.size()));
    QUndoCommand* cmd = makePasteCommand(
        doc_, clipboard_, Eigen::Vector3d(0.08 * pasteCount_, 0.08 * pasteCount_, 0.0),
        tr("Paste %1").arg(what), &why);
    if (cmd == nullptr) {
        error(tr("Paste"), why);
        return;
    }
    doc_->undoStack()->push(cmd);
}

void MainWindow::duplicateSelection() {
    auto copies = copyEntities(*doc_, doc_->selection());
    if (copies.empty()) return;
    QString why;
    const QString what = selectionName();
    QUndoCommand* cmd = makePasteCommand(doc_, std::move(copies), Eigen::Vector3d(0.08, 0.08, 0.0),
                                         tr("Duplicate %1").arg(what), &why);
    if (cmd == nullptr) {
        error(tr("Duplicate"), why);
        return;
    }
    doc_->undoStack()->push(cmd);
}

QString MainWindow::selectionName() const {
    QStringList names;
    for (Id id : doc_->selection())
        if (const auto* e = doc_->scene().find(toEntityId(id))) names << qs(e->name);
    return names.size() == 1 ? names.front() : tr("%n entities", nullptr, int(names.size()));
}

void MainWindow::selectAll() {
    QVector<Id> all;
    for (auto id : doc_->scene().ids())
        all.push_back(toId(id));
    doc_->setSelection(all);
}

QString MainWindow::userGuidePath() {
    const std::string path = core::findDataFile("docs/user-guide.md");
    return path.empty() ? QString() : QFileInfo(qs(path)).absoluteFilePath();
}

void MainWindow::showUserGuide() {
    const QString path = userGuidePath();
    if (path.isEmpty()) {
        error(tr("User guide"),
              tr("The user guide is not installed (docs/user-guide.md in the data folders)."));
        return;
    }
    // Shown in the application (Markdown with its screenshots), so it works offline and
    // without a desktop's file associations.
    auto [dialog, browser, buttons] =
        textDialog(QStringLiteral("userGuideDialog"), tr("tamp-studio user guide"), {860, 900});
    browser->setObjectName(QStringLiteral("userGuide"));
    browser->setOpenExternalLinks(true);
    browser->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);
    QPushButton* external =
        buttons->addButton(tr("Open in the desktop viewer"), QDialogButtonBox::ActionRole);
    connect(external, &QPushButton::clicked, dialog,
            [path] { QDesktopServices::openUrl(QUrl::fromLocalFile(path)); });
    dialog->show();
}

QString MainWindow::shortcutSheet() const {
    QString html = QStringLiteral("<table cellspacing=\"4\">");
    auto row = [&html](const QString& keys, const QString& what) {
        html += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                    .arg(keys.toHtmlEscaped(), what.toHtmlEscaped());
    };
    auto section = [&html](const QString& title) {
        html += QStringLiteral("<tr><td colspan=\"2\"><br><u>%1</u></td></tr>")
                    .arg(title.toHtmlEscaped());
    };
    section(tr("Menus and toolbar"));
    // Every action with a shortcut, from the actions themselves, so the sheet cannot drift.
    for (const QAction* a : actions()) {
        if (a->shortcuts().isEmpty()) continue;
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts())
            keys << k.toString(QKeySequence::NativeText);
        row(keys.join(QStringLiteral(", ")), a->text().remove(QLatin1Char('&')));
    }
    for (const QAction* a : menuBar()->findChildren<QAction*>()) {
        if (a->shortcut().isEmpty() || actions().contains(const_cast<QAction*>(a))) continue;
        row(a->shortcut().toString(QKeySequence::NativeText), a->text().remove(QLatin1Char('&')));
    }
    section(tr("3-D view"));
    row(tr("Left click"), tr("select (Ctrl/Shift: add or toggle)"));
    row(tr("Left drag"), tr("move the selection; from empty floor: rubber-band selection"));
    row(tr("Drag an arrow or the ring"), tr("move along that axis / turn about z"));
    row(tr("Right drag / Alt+left drag"), tr("orbit"));
    row(tr("Middle drag / Shift+right drag"), tr("pan"));
    row(tr("Wheel"), tr("zoom"));
    row(tr("Arrows (Shift: ×10)"), tr("nudge the selection 1 cm (10 cm)"));
    row(tr("PgUp / PgDn"), tr("raise / lower"));
    row(tr("[ / ]"), tr("turn 15° left / right"));
    row(tr("Esc"), tr("leave set-goal mode; clear the selection"));
    section(tr("Text fields"));
    row(QKeySequence(QKeySequence::Undo).toString(QKeySequence::NativeText),
        tr("undoes the typing while a name is being typed; elsewhere the last edit"));
    html += QStringLiteral("</table>");
    return html;
}

void MainWindow::showShortcuts() {
    auto [dialog, text, buttons] =
        textDialog(QStringLiteral("shortcutsDialog"), tr("Keyboard shortcuts"), {560, 620});
    text->setObjectName(QStringLiteral("shortcutSheet"));
    text->setHtml(shortcutSheet());
    dialog->show();
}

MainWindow::TextDialog MainWindow::textDialog(const QString& name, const QString& title,
                                              QSize size) {
    auto* dialog = new QDialog(this);
    dialog->setObjectName(name);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(title);
    auto* v = new QVBoxLayout(dialog);
    auto* text = new QTextBrowser;
    v->addWidget(text);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
    v->addWidget(buttons);
    dialog->resize(size.width(), std::min(size.height(), std::max(480, height() - 40)));
    return {dialog, text, buttons};
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    // A focused spin box or list would take Ctrl+Z for itself (or swallow it), so the undo
    // shortcut did nothing until the 3-D view was clicked. Undo and redo go to the document
    // everywhere in this window, except in a line edit whose text is being typed (modified
    // since it was last set), where they undo the typing.
    if (event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        const bool undoKey = key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo) ||
                             actRedo_->shortcuts().contains(QKeySequence(key->keyCombination()));
        auto* w = qobject_cast<QWidget*>(watched);
        if (undoKey && w && w->window() == this) {
            bool typing = false;
            if (auto* edit = qobject_cast<QLineEdit*>(w))
                typing = !edit->isReadOnly() && edit->isModified() &&
                         qobject_cast<QAbstractSpinBox*>(edit->parentWidget()) == nullptr;
            else if (auto* text = qobject_cast<QPlainTextEdit*>(w))
                typing = !text->isReadOnly();
            else if (auto* rich = qobject_cast<QTextEdit*>(w))
                typing = !rich->isReadOnly();
            if (!typing) {
                event->ignore(); // not taken by the widget: the window's shortcut fires
                return true;
            }
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About tamp-studio"),
                       tr("<b>tamp-studio %1</b><p>Task-and-motion planning for the PAL "
                          "Robotics TIAGo mobile manipulator.</p>")
                           .arg(QString::fromUtf8(core::kVersion)));
}

} // namespace ts::widgets
