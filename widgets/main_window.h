// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QMainWindow>
#include <QString>

class QLabel;

namespace ts::widgets {

/// The tamp-studio main window: menus, docks and the 3-D area.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    /// Opens a world file; shows a dialog (or, when quiet, only logs) on failure.
    bool openWorld(const QString& path);
    [[nodiscard]] QString worldPath() const { return worldPath_; }

public slots:
    void showAbout();

private:
    void buildMenus();

    QLabel* viewport_ = nullptr;
    QString worldPath_;
};

}  // namespace ts::widgets
