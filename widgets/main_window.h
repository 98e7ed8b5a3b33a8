// SPDX-License-Identifier: Apache-2.0
#pragma once

// The tamp-studio main window: menus, toolbar, docks (scene tree, properties, palette, log,
// undo history, goals, planning), the 3-D viewport, file handling with recent files,
// autosave and recovery, and persisted settings.

#include <functional>
#include <vector>

#include <QByteArray>
#include <QMainWindow>
#include <QMessageBox>
#include <QString>

#include "document.h"

class QAction;
class QDialog;
class QDialogButtonBox;
class QDockWidget;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QTextBrowser;
class QUndoView;

namespace ts::tamp {
struct ExecutionRecord;
}

namespace ts::widgets {

class Autosave;
class PropertiesPanel;
class RecentFiles;
class SceneTree;
class Viewport;
class GoalsPanel;
class PlanningPanel;

/// Which primitive the palette adds.
enum class Primitive { Table, Shelf, Box, Cylinder, Sphere };

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr, bool restoreSettings = true);
    ~MainWindow() override;

    [[nodiscard]] Document* document() const { return doc_; }
    [[nodiscard]] Viewport* viewport() const { return viewport_; }
    [[nodiscard]] SceneTree* sceneTree() const { return tree_; }
    [[nodiscard]] GoalsPanel* goalsPanel() const { return goals_; }
    [[nodiscard]] PlanningPanel* planningPanel() const { return planning_; }
    [[nodiscard]] Autosave* autosave() const { return autosave_; }
    [[nodiscard]] QString worldPath() const { return doc_->filePath(); }

    /// Opens a world file (after asking about unsaved changes). A bad file shows a dialog
    /// with the loader's message and leaves the current document untouched.
    bool openWorld(const QString& path);
    /// Opens without the unsaved-changes question (command line, tests).
    bool loadWorld(const QString& path);
    bool saveWorld(const QString& path);
    /// New untitled world from a bundled template: "empty", "tabletop", "shelf", "library".
    bool newFromTemplate(const QString& name);
    /// Asks to save a dirty document; false when the user cancels.
    bool maybeSave();
    /// Offers the autosaves left by a crashed session; true when one was recovered.
    bool offerRecovery();

    /// Adds a primitive or furniture through the undo stack (onto the selected furniture's
    /// top when there is one); returns its id or 0.
    Id addPrimitive(Primitive kind);
    Id importMesh(const QString& path);
    /// File ▸ Robot: plan for this URDF (and optional SRDF) from now on, one undoable edit;
    /// an empty urdf means the bundled TIAGo. Paths are kept relative to the world file's
    /// folder when it has one. A robot the planner cannot use is refused with the reason
    /// (error handler) and nothing changes; returns whether it was taken.
    bool setRobotFiles(const QString& urdf, const QString& srdf = {});

    /// Dialog hooks, replaced by tests: questions return the chosen button; errors and
    /// information are shown (or recorded).
    using QuestionFn = std::function<QMessageBox::StandardButton(
        const QString& title, const QString& text, QMessageBox::StandardButtons buttons)>;
    using MessageFn = std::function<void(const QString& title, const QString& text)>;
    void setQuestionHandler(QuestionFn fn) { ask_ = std::move(fn); }
    void setErrorHandler(MessageFn fn) { showError_ = std::move(fn); }
    /// Save-file dialog hook (tests): returns the chosen path, "" for cancel.
    using SaveFileFn =
        std::function<QString(const QString& title, const QString& start, const QString& filter)>;
    void setSaveFileHandler(SaveFileFn fn) { saveFile_ = std::move(fn); }
    /// Where the user guide is (the installed docs, else the source tree's); "" if absent.
    [[nodiscard]] static QString userGuidePath();
    /// The keyboard shortcuts as a table (the Help menu's sheet).
    [[nodiscard]] QString shortcutSheet() const;

    /// Appends a line to the log dock (thread-safe: queued to the GUI thread).
    void log(const QString& line, bool warning = false);
    [[nodiscard]] QString logText() const;

public slots:
    void showAbout();
    void showUserGuide();
    void showShortcuts();
    void undo();
    void redo();
    void deleteSelection();
    void duplicateSelection();
    void copySelection();
    void cutSelection();
    void paste();
    void selectAll();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildActions();
    void buildMenus();
    void buildDocks();
    void buildToolbar();
    QDockWidget* addDock(const QString& title, const QString& objectName, QWidget* content,
                         Qt::DockWidgetArea area);
    void restoreSettings();
    void saveSettings() const;
    void updateTitle();
    void updateActions();
    bool save();
    bool saveAs();
    void revert();
    void openDialog();
    void importMeshDialog();
    void reparent(Id id, Id newParent);
    void error(const QString& title, const QString& text);
    QMessageBox::StandardButton question(const QString& title, const QString& text,
                                         QMessageBox::StandardButtons buttons);
    QString saveFileName(const QString& title, const QString& fileName, const QString& filter);
    /// The folder a file dialog starts in: the world file's, else the last one used.
    [[nodiscard]] QString documentFolder() const;
    void exportPng();
    void exportDialog(int kind);
    void exportRos(const tamp::ExecutionRecord& record, const QString& base);
    void plannerSettingsDialog();
    void robotDialog();
    void rememberFolder(const QString& path);
    [[nodiscard]] QString selectionName() const;
    /// A non-modal dialog with a text browser and a Close button (Help menu).
    struct TextDialog {
        QDialog* dialog;
        QTextBrowser* text;
        QDialogButtonBox* buttons;
    };
    TextDialog textDialog(const QString& name, const QString& title, QSize size);
    [[nodiscard]] QString lastFolder() const;

    Document* doc_ = nullptr;
    Autosave* autosave_ = nullptr;
    RecentFiles* recent_ = nullptr;
    Viewport* viewport_ = nullptr;
    SceneTree* tree_ = nullptr;
    PropertiesPanel* properties_ = nullptr;
    GoalsPanel* goals_ = nullptr;
    PlanningPanel* planning_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QUndoView* history_ = nullptr;
    QLabel* hoverLabel_ = nullptr;
    QLabel* cursorLabel_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* docksMenu_ = nullptr;
    QMenu* exportMenu_ = nullptr;
    std::vector<world::Entity> clipboard_;
    int pasteCount_ = 0;
    std::function<void()> defaultLayout_;
    bool shownOnce_ = false;
    bool layoutRestored_ = false;
    QByteArray pendingState_;       ///< saved dock layout, applied at the first show
    bool pendingCollapsed_ = false; ///< saved "planning dock collapsed"
    int expandedPlanningHeight_ = 0;
    QuestionFn ask_;
    MessageFn showError_;
    SaveFileFn saveFile_;

    QAction* actNew_ = nullptr;
    QAction* actOpen_ = nullptr;
    QAction* actSave_ = nullptr;
    QAction* actSaveAs_ = nullptr;
    QAction* actRevert_ = nullptr;
    QAction* actImport_ = nullptr;
    QAction* actQuit_ = nullptr;
    QAction* actUndo_ = nullptr;
    QAction* actRedo_ = nullptr;
    QAction* actCut_ = nullptr;
    QAction* actCopy_ = nullptr;
    QAction* actPaste_ = nullptr;
    QAction* actDuplicate_ = nullptr;
    QAction* actDelete_ = nullptr;
    QAction* actRename_ = nullptr;
    QAction* actSelectAll_ = nullptr;
    QAction* actFit_ = nullptr;
    QAction* actGridSnap_ = nullptr;
    QAction* actSetGoal_ = nullptr;
    QAction* actEndGoal_ = nullptr;
    QAction* actPlan_ = nullptr;
    QAction* actCancel_ = nullptr;
    QAction* actSettings_ = nullptr;
};

} // namespace ts::widgets
