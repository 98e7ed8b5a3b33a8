// SPDX-License-Identifier: Apache-2.0
#include "properties_panel.h"

#include <cmath>
#include <numbers>

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "commands.h"
#include "world/furniture.h"
#include "world/support.h"

namespace ts::widgets {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q) {
    const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    // ZYX (yaw, pitch, roll), stable near |pitch| = 90°.
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    double roll = 0.0, yaw = 0.0;
    if (std::abs(r(2, 0)) < 1.0 - 1e-9) {
        roll = std::atan2(r(2, 1), r(2, 2));
        yaw = std::atan2(r(1, 0), r(0, 0));
    } else {
        yaw = std::atan2(-r(0, 1), r(1, 1));
    }
    return {roll, pitch, yaw};
}

Eigen::Quaterniond fromRollPitchYaw(double roll, double pitch, double yaw) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .normalized();
}

QDoubleSpinBox* makeSpin(double lo, double hi, int decimals, double step, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setDecimals(decimals);
    s->setSingleStep(step);
    s->setSuffix(suffix);
    s->setKeyboardTracking(false);
    s->setAccelerated(true);
    return s;
}

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

// ---- PoseEditor ----------------------------------------------------------------------

PoseEditor::PoseEditor(const QString& objectPrefix, QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int i = 0; i < 6; ++i) {
        spins_[i] = i < 3 ? makeSpin(-100.0, 100.0, 3, 0.01, QStringLiteral(" m"))
                          : makeSpin(-180.0, 180.0, 1, 5.0, QStringLiteral("°"));
        if (i >= 3) spins_[i]->setWrapping(true);
        spins_[i]->setObjectName(objectPrefix + QString::fromLatin1(names[i]));
        form->addRow(QString::fromLatin1(names[i]), spins_[i]);
        connect(spins_[i], &QDoubleSpinBox::valueChanged, this, [this, i] { emit edited(i); });
    }
}

void PoseEditor::setPose(const geometry::Pose& pose) {
    const Eigen::Vector3d rpy = rollPitchYaw(pose.orientation);
    const double v[6] = {pose.position.x(), pose.position.y(), pose.position.z(),
                         rpy.x() / kDeg,    rpy.y() / kDeg,    rpy.z() / kDeg};
    for (int i = 0; i < 6; ++i) {
        const QSignalBlocker block(spins_[i]);
        spins_[i]->setValue(v[i]);
    }
}

geometry::Pose PoseEditor::pose() const {
    return {Eigen::Vector3d(spins_[0]->value(), spins_[1]->value(), spins_[2]->value()),
            fromRollPitchYaw(spins_[3]->value() * kDeg, spins_[4]->value() * kDeg,
                             spins_[5]->value() * kDeg)};
}

void PoseEditor::setPlanar(bool planar) {
    auto* form = static_cast<QFormLayout*>(layout());
    for (int i : {2, 3, 4})
        form->setRowVisible(i, !planar);
}

// ---- PropertiesPanel -----------------------------------------------------------------

PropertiesPanel::PropertiesPanel(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    setObjectName(QStringLiteral("propertiesPanel"));
    auto* v = new QVBoxLayout(this);
    header_ = new QLabel(tr("Nothing selected"));
    header_->setWordWrap(true);
    v->addWidget(header_);

    general_ = new QGroupBox(tr("Entity"));
    auto* gf = new QFormLayout(general_);
    name_ = new QLineEdit;
    name_->setObjectName(QStringLiteral("propName"));
    gf->addRow(tr("Name"), name_);
    kind_ = new QComboBox;
    kind_->setObjectName(QStringLiteral("propKind"));
    kind_->addItem(tr("Item (movable)"));
    kind_->addItem(tr("Furniture (static)"));
    gf->addRow(tr("Kind"), kind_);
    graspable_ = new QCheckBox(tr("Graspable"));
    graspable_->setObjectName(QStringLiteral("propGraspable"));
    gf->addRow(QString(), graspable_);
    colour_ = new QPushButton;
    colour_->setObjectName(QStringLiteral("propColour"));
    gf->addRow(tr("Colour"), colour_);
    reference_ = new QLabel;
    reference_->setWordWrap(true);
    gf->addRow(tr("Reference"), reference_);
    v->addWidget(general_);

    shapeBox_ = new QGroupBox(tr("Shape"));
    auto* sf = new QFormLayout(shapeBox_);
    shapeType_ = new QLabel;
    sf->addRow(tr("Type"), shapeType_);
    for (int i = 0; i < 3; ++i) {
        size_[i] = makeSpin(0.001, 20.0, 3, 0.01, QStringLiteral(" m"));
        size_[i]->setObjectName(QStringLiteral("propSize%1").arg(i));
        sizeLabel_[i] = new QLabel;
        sf->addRow(sizeLabel_[i], size_[i]);
    }
    boards_ = new QSpinBox;
    boards_->setRange(1, 12);
    boards_->setKeyboardTracking(false);
    boardsLabel_ = new QLabel(tr("Boards"));
    sf->addRow(boardsLabel_, boards_);
    v->addWidget(shapeBox_);

    localBox_ = new QGroupBox(tr("Pose in the parent frame"));
    local_ = new PoseEditor(QStringLiteral("local_"));
    (new QVBoxLayout(localBox_))->addWidget(local_);
    v->addWidget(localBox_);
    worldBox_ = new QGroupBox(tr("Pose in the world frame"));
    world_ = new PoseEditor(QStringLiteral("world_"));
    (new QVBoxLayout(worldBox_))->addWidget(world_);
    v->addWidget(worldBox_);
    robotBox_ = new QGroupBox(tr("Robot start (base on the floor)"));
    robot_ = new PoseEditor(QStringLiteral("robot_"));
    robot_->setPlanar(true);
    (new QVBoxLayout(robotBox_))->addWidget(robot_);
    v->addWidget(robotBox_);
    v->addStretch(1);

    connect(name_, &QLineEdit::editingFinished, this, &PropertiesPanel::editName);
    connect(kind_, &QComboBox::activated, this, [this](int index) {
        editProperty(tr("Change kind of %1"), {}, [index](world::Entity& e) {
            e.kind = index == 0 ? world::EntityKind::Item : world::EntityKind::Furniture;
            if (e.kind == world::EntityKind::Furniture) e.graspable = false;
        });
    });
    connect(graspable_, &QCheckBox::clicked, this, [this](bool on) {
        editProperty(on ? tr("Make %1 graspable") : tr("Make %1 not graspable"), {},
                     [on](world::Entity& e) { e.graspable = on; });
    });
    connect(colour_, &QPushButton::clicked, this, &PropertiesPanel::pickColour);
    for (int i = 0; i < 3; ++i) {
        connect(size_[i], &QDoubleSpinBox::valueChanged, this, [this, i](double value) {
            editProperty(tr("Resize %1"), QStringLiteral("size%1-%2").arg(i).arg(editSerial_),
                         [i, value](world::Entity& e) {
                             if (e.furniture == world::FurnitureType::Table) {
                                 double* f[3] = {&e.table.width, &e.table.depth, &e.table.height};
                                 *f[i] = value;
                                 return;
                             }
                             if (e.furniture == world::FurnitureType::Shelf) {
                                 double* f[3] = {&e.shelf.width, &e.shelf.depth, &e.shelf.height};
                                 *f[i] = value;
                                 return;
                             }
                             if (e.shapes.empty()) return;
                             std::visit(
                                 [&](auto& s) {
                                     using S = std::decay_t<decltype(s)>;
                                     if constexpr (std::is_same_v<S, geometry::Box>)
                                         s.size[i] = value;
                                     else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
                                         if (i == 0)
                                             s.radius = value;
                                         else
                                             s.height = value;
                                     } else if constexpr (std::is_same_v<S, geometry::Sphere>)
                                         s.radius = value;
                                     else if constexpr (std::is_same_v<S, geometry::Capsule>) {
                                         if (i == 0)
                                             s.radius = value;
                                         else
                                             s.length = value;
                                     }
                                 },
                                 e.shapes[0].shape);
                         });
        });
    }
    connect(boards_, &QSpinBox::valueChanged, this, [this](int n) {
        editProperty(tr("Change boards of %1"), QStringLiteral("boards-%1").arg(editSerial_),
                     [n](world::Entity& e) { e.shelf.boards = n; });
    });
    connect(local_, &PoseEditor::edited, this, &PropertiesPanel::editLocalPose);
    connect(world_, &PoseEditor::edited, this, &PropertiesPanel::editWorldPose);
    connect(robot_, &PoseEditor::edited, this, &PropertiesPanel::editRobot);

    connect(doc_, &Document::selectionChanged, this, [this] {
        ++editSerial_;
        refresh();
    });
    connect(doc_, &Document::worldReset, this, &PropertiesPanel::refresh);
    connect(doc_, &Document::structureChanged, this, &PropertiesPanel::refresh);
    connect(doc_, &Document::entityChanged, this, &PropertiesPanel::onEntityChanged);
    refresh();
}

void PropertiesPanel::onEntityChanged(quint32 id) {
    // A child moves with its parent, so any change may move the world pose shown.
    if (current_ != 0 && (id == current_ || id != kRobotId)) refresh();
}

void PropertiesPanel::refresh() {
    updating_ = true;
    const QVector<Id> sel = doc_->selection();
    current_ = sel.isEmpty() ? 0 : sel.front();
    const world::Entity* e = doc_->scene().find(toEntityId(current_));
    const bool robot = current_ == kRobotId;
    general_->setVisible(e != nullptr);
    shapeBox_->setVisible(e != nullptr && e->kind != world::EntityKind::Frame);
    localBox_->setVisible(e != nullptr);
    worldBox_->setVisible(e != nullptr);
    robotBox_->setVisible(robot);
    if (robot) {
        header_->setText(tr("<b>Robot start pose</b>"));
        const auto& r = doc_->world().robot;
        robot_->setPose(geometry::Pose::fromXyzYaw(r.x, r.y, 0.0, r.yaw));
    } else if (e == nullptr) {
        header_->setText(tr("Nothing selected. Click an object in the view or the scene tree."));
    } else {
        header_->setText(
            sel.size() > 1
                ? tr("<b>%1</b> (and %2 more selected)").arg(qs(e->name)).arg(sel.size() - 1)
                : tr("<b>%1</b>").arg(qs(e->name)));
        if (!name_->hasFocus() || name_->text() != qs(e->name)) name_->setText(qs(e->name));
        const bool furnitureType = e->furniture != world::FurnitureType::None;
        kind_->setCurrentIndex(e->kind == world::EntityKind::Item ? 0 : 1);
        kind_->setEnabled(!furnitureType && e->kind != world::EntityKind::Frame);
        graspable_->setChecked(e->graspable);
        graspable_->setEnabled(e->kind == world::EntityKind::Item);
        const QColor c =
            QColor::fromRgbF(float(e->colour.r), float(e->colour.g), float(e->colour.b));
        colour_->setText(c.name());
        colour_->setStyleSheet(QStringLiteral("QPushButton { background: %1; color: %2; }")
                                   .arg(c.name(), c.lightnessF() > 0.55 ? "black" : "white"));
        QString ref = tr("the world");
        if (const auto* p = doc_->scene().find(e->parent)) ref = qs(p->name);
        if (!e->parentSurface.empty()) ref += tr(", surface “%1”").arg(qs(e->parentSurface));
        reference_->setText(ref);

        QString type;
        QStringList labels;
        double values[3] = {0, 0, 0};
        bool boards = false;
        bool editable = true;
        if (e->furniture == world::FurnitureType::Table) {
            type = tr("table");
            labels = {tr("Width"), tr("Depth"), tr("Height")};
            values[0] = e->table.width, values[1] = e->table.depth, values[2] = e->table.height;
        } else if (e->furniture == world::FurnitureType::Shelf) {
            type = tr("shelf");
            labels = {tr("Width"), tr("Depth"), tr("Height")};
            values[0] = e->shelf.width, values[1] = e->shelf.depth, values[2] = e->shelf.height;
            boards = true;
            boards_->setValue(e->shelf.boards);
        } else if (!e->shapes.empty()) {
            const auto& s = e->shapes[0].shape;
            type = QString::fromUtf8(geometry::toString(geometry::shapeType(s)));
            if (e->shapes.size() > 1) type += tr(" (+%1 more shapes)").arg(e->shapes.size() - 1);
            if (const auto* b = std::get_if<geometry::Box>(&s)) {
                labels = {tr("Size x"), tr("Size y"), tr("Size z")};
                values[0] = b->size.x(), values[1] = b->size.y(), values[2] = b->size.z();
            } else if (const auto* cy = std::get_if<geometry::Cylinder>(&s)) {
                labels = {tr("Radius"), tr("Height")};
                values[0] = cy->radius, values[1] = cy->height;
            } else if (const auto* sp = std::get_if<geometry::Sphere>(&s)) {
                labels = {tr("Radius")};
                values[0] = sp->radius;
            } else if (const auto* ca = std::get_if<geometry::Capsule>(&s)) {
                labels = {tr("Radius"), tr("Length")};
                values[0] = ca->radius, values[1] = ca->length;
            } else if (const auto* m = std::get_if<geometry::Mesh>(&s)) {
                type = tr("mesh: %1 (scale %2)").arg(qs(m->source)).arg(m->scale);
                editable = false;
            }
        }
        shapeType_->setText(type);
        auto* sf = static_cast<QFormLayout*>(shapeBox_->layout());
        for (int i = 0; i < 3; ++i) {
            const bool show = i < labels.size();
            sf->setRowVisible(size_[i], show);
            if (show) {
                sizeLabel_[i]->setText(labels[i]);
                size_[i]->setValue(values[i]);
                size_[i]->setEnabled(editable);
            }
        }
        sf->setRowVisible(boards_, boards);
        local_->setPose(e->local);
        world_->setPose(doc_->scene().globalPose(e->id));
    }
    updating_ = false;
}

void PropertiesPanel::editName() {
    if (updating_ || current_ == 0 || current_ == kRobotId) return;
    const auto* e = doc_->scene().find(toEntityId(current_));
    const QString name = name_->text().trimmed();
    if (e == nullptr || name == qs(e->name)) return;
    if (name.isEmpty() || doc_->scene().find(name.toStdString())) {
        emit errorOccurred(name.isEmpty() ? tr("A name cannot be empty.")
                                          : tr("The name “%1” is already used.").arg(name));
        name_->setText(qs(e->name));
        return;
    }
    doc_->undoStack()->push(new RenameCommand(doc_, current_, name));
}

void PropertiesPanel::editProperty(const QString& text, const QString& key,
                                   const std::function<void(world::Entity&)>& change) {
    if (updating_ || current_ == 0 || current_ == kRobotId) return;
    const auto* e = doc_->scene().find(toEntityId(current_));
    if (e == nullptr) return;
    world::Entity after = *e;
    change(after);
    if (after.furniture == world::FurnitureType::Table) {
        if (auto st = world::validate(after.table); !st) {
            emit errorOccurred(qs(st.error().message));
            refresh();
            return;
        }
    } else if (after.furniture == world::FurnitureType::Shelf) {
        if (auto st = world::validate(after.shelf); !st) {
            emit errorOccurred(qs(st.error().message));
            refresh();
            return;
        }
    } else if (!after.surfaces.empty() && after.surface("top") != nullptr) {
        // A plain box with a top keeps its top where the box now ends.
        if (auto top = world::topSurfaceOf(after)) {
            for (auto& s : after.surfaces)
                if (s.name == "top") s = *top;
        }
    }
    // Something resting on a surface keeps its bottom on it when it grows or shrinks.
    if (!after.parentSurface.empty() && after.furniture == world::FurnitureType::None)
        after.local.position.z() += world::restingOffset(after) - world::restingOffset(*e);
    for (const auto& s : after.shapes) {
        if (auto st = geometry::validateShape(s.shape); !st) {
            emit errorOccurred(qs(st.error().message));
            refresh();
            return;
        }
    }
    // The undo label names the entity ("Resize cube1"); `text` has a %1 for it.
    doc_->undoStack()->push(
        new PropertiesCommand(doc_, current_, std::move(after), text.arg(qs(e->name)), key));
}

void PropertiesPanel::editLocalPose(int field) {
    if (updating_ || current_ == 0 || current_ == kRobotId) return;
    const auto* e = doc_->scene().find(toEntityId(current_));
    if (e == nullptr) return;
    doc_->undoStack()->push(
        new MoveCommand(doc_, {{current_, e->local, local_->pose()}}, (editSerial_ << 4) | field));
}

void PropertiesPanel::editWorldPose(int field) {
    if (updating_ || current_ == 0 || current_ == kRobotId) return;
    const auto* e = doc_->scene().find(toEntityId(current_));
    if (e == nullptr) return;
    const geometry::Pose parent = doc_->scene().parentFramePose(e->parent, e->parentSurface);
    const geometry::Pose local = parent.inverse() * world_->pose();
    doc_->undoStack()->push(
        new MoveCommand(doc_, {{current_, e->local, local}}, (editSerial_ << 4) | (8 + field)));
}

void PropertiesPanel::editRobot(int field) {
    if (updating_ || current_ != kRobotId) return;
    world::RobotStart r = doc_->world().robot;
    const geometry::Pose p = robot_->pose();
    r.x = p.position.x();
    r.y = p.position.y();
    r.yaw = p.yaw();
    doc_->undoStack()->push(new RobotStartCommand(doc_, r, (editSerial_ << 4) | field));
}

void PropertiesPanel::pickColour() {
    const auto* e = doc_->scene().find(toEntityId(current_));
    if (e == nullptr) return;
    const QColor start =
        QColor::fromRgbF(float(e->colour.r), float(e->colour.g), float(e->colour.b));
    const QColor c = QColorDialog::getColor(start, this, tr("Colour of %1").arg(qs(e->name)));
    if (!c.isValid()) return;
    editProperty(tr("Change colour of %1"), {}, [c](world::Entity& ent) {
        ent.colour = {c.redF(), c.greenF(), c.blueF(), ent.colour.a};
    });
}

} // namespace ts::widgets
