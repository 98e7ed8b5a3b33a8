// SPDX-License-Identifier: Apache-2.0
#pragma once

// The properties dock's widget: name, kind, shape and size, colour, graspable, furniture
// parameters, and the pose both in the parent frame and in the world frame (both editable).
// Every edit is pushed as an undo command; spin-box bursts on one field merge.

#include <QWidget>

#include "document.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace ts::widgets {

/// Six spin boxes: x, y, z (m) and roll, pitch, yaw (degrees).
class PoseEditor : public QWidget {
    Q_OBJECT
public:
    explicit PoseEditor(const QString& objectPrefix, QWidget* parent = nullptr);
    void setPose(const geometry::Pose& pose);
    [[nodiscard]] geometry::Pose pose() const;
    void setPlanar(bool planar); ///< only x, y and yaw (the robot's base)

signals:
    void edited(int field); ///< 0..5

private:
    QDoubleSpinBox* spins_[6] = {};
};

class PropertiesPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertiesPanel(Document* doc, QWidget* parent = nullptr);

    /// The entity shown (first of the selection), 0 when none.
    [[nodiscard]] Id current() const { return current_; }

signals:
    void errorOccurred(const QString& message);

private:
    void refresh();
    void onEntityChanged(quint32 id);
    void editName();
    void editProperty(const QString& text, const QString& key,
                      const std::function<void(world::Entity&)>& change);
    void editLocalPose(int field);
    void editWorldPose(int field);
    void editRobot(int field);
    void pickColour();

    Document* doc_;
    Id current_ = 0;
    bool updating_ = false;
    int editSerial_ = 0;

    QLabel* header_ = nullptr;
    QGroupBox* general_ = nullptr;
    QLineEdit* name_ = nullptr;
    QComboBox* kind_ = nullptr;
    QCheckBox* graspable_ = nullptr;
    QPushButton* colour_ = nullptr;
    QLabel* reference_ = nullptr;
    QGroupBox* shapeBox_ = nullptr;
    QLabel* shapeType_ = nullptr;
    QDoubleSpinBox* size_[3] = {};
    QLabel* sizeLabel_[3] = {};
    QSpinBox* boards_ = nullptr;
    QLabel* boardsLabel_ = nullptr;
    QGroupBox* localBox_ = nullptr;
    PoseEditor* local_ = nullptr;
    QGroupBox* worldBox_ = nullptr;
    PoseEditor* world_ = nullptr;
    QGroupBox* robotBox_ = nullptr;
    PoseEditor* robot_ = nullptr;
};

} // namespace ts::widgets
