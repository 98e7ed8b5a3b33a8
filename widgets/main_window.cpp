// SPDX-License-Identifier: Apache-2.0
#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "core/version.h"

namespace ts::widgets {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(QStringLiteral("tamp-studio"));
    setObjectName(QStringLiteral("MainWindow"));
    viewport_ = new QLabel(tr("3-D view"), this);
    viewport_->setObjectName(QStringLiteral("viewport"));
    viewport_->setAlignment(Qt::AlignCenter);
    viewport_->setMinimumSize(320, 240);
    viewport_->setStyleSheet(QStringLiteral("QLabel { background: #30343a; color: #aab; }"));
    setCentralWidget(viewport_);
    buildMenus();
    statusBar()->showMessage(tr("Ready"));
    resize(1280, 800);
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("menuEdit"));
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("menuView"));
    QMenu* plan = menuBar()->addMenu(tr("&Plan"));
    plan->setObjectName(QStringLiteral("menuPlan"));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("menuHelp"));
    QAction* about = help->addAction(tr("&About tamp-studio"), this, &MainWindow::showAbout);
    about->setObjectName(QStringLiteral("actionAbout"));
}

bool MainWindow::openWorld(const QString& path) {
    const QFileInfo info(path);
    if (!info.isFile()) {
        QMessageBox::warning(this, tr("Open world"), tr("Cannot open '%1': no such file.").arg(path));
        return false;
    }
    worldPath_ = info.absoluteFilePath();
    setWindowTitle(QStringLiteral("%1 — tamp-studio").arg(info.fileName()));
    viewport_->setText(tr("3-D view\n%1").arg(info.fileName()));
    return true;
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About tamp-studio"),
                       tr("<b>tamp-studio %1</b><p>Task-and-motion planning for the PAL "
                          "Robotics TIAGo mobile manipulator.</p>")
                           .arg(QString::fromUtf8(core::kVersion)));
}

}  // namespace ts::widgets
