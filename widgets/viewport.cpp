// SPDX-License-Identifier: Apache-2.0
#include "viewport.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLWidget>
#include <QPainter>
#include <QRubberBand>
#include <QVBoxLayout>
#include <QWheelEvent>

#include "commands.h"
#include "planning.h"
#include "render/offscreen_context.h"
#include "render/scene_draw.h"
#include "tamp/world_robot.h"
#include "world/support.h"

namespace ts::widgets {

namespace {

void* qtGlLoader(const char* name) {
    QOpenGLContext* ctx = QOpenGLContext::currentContext();
    return ctx ? reinterpret_cast<void*>(ctx->getProcAddress(name)) : nullptr;
}

/// True when the platform can give a 3.3 core context (checked once, off-screen).
bool platformHasGl33() {
    static const bool ok = [] {
        QOpenGLContext ctx;
        QSurfaceFormat fmt;
        fmt.setVersion(3, 3);
        fmt.setProfile(QSurfaceFormat::CoreProfile);
        ctx.setFormat(fmt);
        if (!ctx.create()) return false;
        QOffscreenSurface surface;
        surface.setFormat(ctx.format());
        surface.create();
        if (!surface.isValid() || !ctx.makeCurrent(&surface)) return false;
        const auto v = ctx.format().version();
        ctx.doneCurrent();
        return v >= qMakePair(3, 3) &&
               ctx.format().profile() != QSurfaceFormat::CompatibilityProfile;
    }();
    return ok;
}

Eigen::Vector3d rayPlane(const render::Ray& r, double z, bool* ok) {
    if (std::abs(r.direction.z()) < 1e-9) {
        *ok = false;
        return r.origin;
    }
    const double t = (z - r.origin.z()) / r.direction.z();
    *ok = t > 0;
    return r.origin + t * r.direction;
}

/// Parameter along the line (o, a) of the point closest to the ray.
double closestOnAxis(const render::Ray& r, const Eigen::Vector3d& o, const Eigen::Vector3d& a,
                     bool* ok) {
    const Eigen::Vector3d w0 = o - r.origin;
    const double b = a.dot(r.direction);
    const double denom = 1.0 - b * b;
    if (std::abs(denom) < 1e-6) {
        *ok = false;
        return 0.0;
    }
    *ok = true;
    return (b * r.direction.dot(w0) - a.dot(w0)) / denom;
}

double snap(double v, double step) {
    return std::round(v / step) * step;
}

constexpr double kGridStep = 0.05;
constexpr double kYawStep = std::numbers::pi / 12.0;

} // namespace

/// The GL back end: a QOpenGLWidget child that draws with the engine's renderer. Mouse and
/// key events pass through to the Viewport.
class GlSurface : public QOpenGLWidget {
public:
    explicit GlSurface(Viewport* owner) : QOpenGLWidget(owner), owner_(owner) {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setFocusPolicy(Qt::NoFocus);
    }
    ~GlSurface() override {
        makeCurrent();
        owner_->glRenderer_.reset();
        doneCurrent();
    }

protected:
    void initializeGL() override {
        auto r = render::Renderer::create(&qtGlLoader);
        if (!r) {
            owner_->backendError_ = QString::fromStdString(r.error().format());
            return;
        }
        owner_->glRenderer_ = std::move(*r);
    }
    void paintGL() override {
        const qreal dpr = devicePixelRatioF();
        owner_->renderGl(int(width() * dpr), int(height() * dpr), defaultFramebufferObject());
    }

private:
    Viewport* owner_;
};

Viewport::Viewport(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    if (const auto& model = tiagoModel()) robot_ = *model;
    const QByteArray force = qgetenv("TS_VIEWPORT");
    const bool wantGl = force == "gl" || (force != "software" && platformHasGl33());
    if (wantGl) {
        glWidget_ = new GlSurface(this);
        auto* layout = new QVBoxLayout(this);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(glWidget_);
    }
    hoverTimer_.setSingleShot(true);
    hoverTimer_.setInterval(40);
    connect(&hoverTimer_, &QTimer::timeout, this, [this] { updateHover(hoverPos_); });
    for (auto sig :
         {&Document::worldReset, &Document::structureChanged, &Document::selectionChanged})
        connect(doc_, sig, this, &Viewport::refresh);
    connect(doc_, &Document::entityChanged, this, &Viewport::refresh);
    connect(doc_, &Document::goalsChanged, this, &Viewport::refresh);
    // The world's robot (File ▸ Robot, <robot urdf>): drawn as planned; one that cannot be
    // loaded is drawn as the bundled TIAGo (planning reports why it cannot be used).
    connect(doc_, &Document::robotDescriptionChanged, this, [this] {
        const world::RobotDescription& rd = doc_->world().robotDescription;
        auto model = rd.empty() ? tiagoModel() : tamp::worldRobot(rd);
        if (!model) model = tiagoModel();
        robot_ = model ? *model : nullptr;
        refresh();
    });
    lastNudge_.start();
}

Viewport::~Viewport() {
    if (soft_) {
        (void)soft_->makeCurrent();
        softRenderer_.reset();
        soft_.reset();
    }
}

QString Viewport::backendDescription() const {
    if (glWidget_) {
        return backendError_.isEmpty() ? tr("OpenGL (QOpenGLWidget)")
                                       : tr("OpenGL unavailable: %1").arg(backendError_);
    }
    if (soft_) return tr("software (OSMesa): %1").arg(QString::fromStdString(soft_->description()));
    return backendError_.isEmpty() ? tr("software (OSMesa)")
                                   : tr("no renderer: %1").arg(backendError_);
}

bool Viewport::renderingAvailable() const {
    return glWidget_ ? glRenderer_ != nullptr : softRenderer_ != nullptr || backendError_.isEmpty();
}

void Viewport::setHooks(OptionsFn options, OverlayFn overlay) {
    optionsHook_ = std::move(options);
    overlay_ = std::move(overlay);
    refresh();
}

void Viewport::setMode(Mode mode) {
    mode_ = mode;
    setCursor(mode == Mode::SetGoal ? Qt::PointingHandCursor : Qt::ArrowCursor);
    refresh();
}

void Viewport::setShowPaths(bool on) {
    showPaths_ = on;
    refresh();
}

void Viewport::refresh() {
    softDirty_ = true;
    if (glWidget_) glWidget_->update();
    update();
}

double Viewport::aspect() const {
    return height() > 0 ? double(width()) / height() : 1.0;
}

Eigen::AlignedBox3d Viewport::sceneBox() const {
    Eigen::AlignedBox3d box;
    const geometry::Aabb b = doc_->scene().bounds();
    if (!b.empty()) box.extend(b.min), box.extend(b.max);
    const auto& r = doc_->world().robot;
    box.extend(Eigen::Vector3d(r.x - 0.3, r.y - 0.3, 0.0));
    box.extend(Eigen::Vector3d(r.x + 0.3, r.y + 0.3, 1.2));
    // The robot as drawn at its start (head, tucked arm): its link frames with a margin for
    // the link's own size, so the framed view never cuts it off.
    if (robot_) {
        render::DrawData robot;
        render::addRobot(robot, *robot_, render::startConfiguration(*robot_, r));
        const Eigen::Vector3d margin = Eigen::Vector3d::Constant(0.12);
        for (const auto& item : robot.items) {
            const Eigen::Vector3d p = item.world_T_shape.translation();
            box.extend(p - margin);
            box.extend(p + margin);
        }
    }
    return box;
}

void Viewport::fitToScene() {
    cameraTouched_ = false;
    render::fitTo(camera_, sceneBox(), aspect());
    refresh();
}

void Viewport::setNamedView(render::NamedView view) {
    cameraTouched_ = true;
    render::setView(camera_, view, sceneBox(), aspect());
    refresh();
}

// ---- frame building ------------------------------------------------------------------

std::optional<Eigen::Vector3d> Viewport::gizmoCentre() const {
    const auto sel = doc_->selection();
    if (sel.isEmpty()) return std::nullopt;
    if (sel.front() == kRobotId) {
        const auto& r = doc_->world().robot;
        return Eigen::Vector3d(r.x, r.y, 0.05);
    }
    const auto* e = doc_->scene().find(toEntityId(sel.front()));
    if (e == nullptr) return std::nullopt;
    const geometry::Aabb b = doc_->scene().worldAabb(e->id);
    return b.empty() ? doc_->scene().globalPose(e->id).position : b.centre();
}

double Viewport::gizmoSize() const {
    const auto sel = doc_->selection();
    if (sel.isEmpty()) return 0.2;
    if (sel.front() == kRobotId) return 0.6;
    const geometry::Aabb b = doc_->scene().worldAabb(toEntityId(sel.front()));
    // Sized to the object, but never too small to grab on screen.
    const double extent = b.empty() ? 0.1 : b.size().maxCoeff();
    return std::max({0.7 * extent + 0.08, 0.04 * camera_.distance, 0.12});
}

std::uint32_t Viewport::gizmoHandleNear(const QPoint& pos) const {
    const auto c = gizmoCentre();
    if (!c || mode_ != Mode::Edit) return 0;
    const double s = gizmoSize();
    const bool robot = doc_->selection().front() == kRobotId;
    constexpr double kGrabPixels = 6.0;
    std::uint32_t best = 0;
    double bestDistance = kGrabPixels;
    const QPointF p(pos);
    for (const auto& [dir, id] : {std::pair{Eigen::Vector3d::UnitX().eval(), kGizmoX},
                                  std::pair{Eigen::Vector3d::UnitY().eval(), kGizmoY},
                                  std::pair{Eigen::Vector3d::UnitZ().eval(), kGizmoZ}}) {
        if (robot && id == kGizmoZ) continue;
        // From a little off the centre (the centre itself belongs to the object) to the tip.
        const auto a = toWidget(*c + dir * (0.15 * s));
        const auto b = toWidget(*c + dir * (s + 0.16 * s));
        if (!a || !b) continue;
        const QPointF ab = *b - *a;
        const double len2 = QPointF::dotProduct(ab, ab);
        if (len2 < 4.0) continue; // the arrow points at the camera: nothing to grab
        const double t = std::clamp(QPointF::dotProduct(p - *a, ab) / len2, 0.0, 1.0);
        const QPointF d = p - (*a + t * ab);
        const double dist = std::hypot(d.x(), d.y());
        if (dist < bestDistance) bestDistance = dist, best = id;
    }
    return best;
}

void Viewport::appendGizmo(render::DrawData& out) const {
    const auto c = gizmoCentre();
    if (!c || mode_ != Mode::Edit) return;
    const double s = gizmoSize();
    const bool robot = doc_->selection().front() == kRobotId;
    auto axis = [&](const Eigen::Vector3d& dir, std::uint32_t id, render::Rgba colour) {
        const Eigen::Quaterniond q =
            Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir);
        render::DrawItem shaft;
        shaft.shape = render::Shape::cylinder(0.012 * s + 0.002, s);
        shaft.world_T_shape = Eigen::Translation3d(*c + dir * (s / 2)) * q;
        shaft.color = colour;
        shaft.entityId = id;
        shaft.flags = render::kNoShadow;
        out.items.push_back(shaft);
        render::DrawItem tip;
        tip.shape = render::Shape::cone(0.05 * s + 0.006, 0.16 * s + 0.01);
        tip.world_T_shape = Eigen::Translation3d(*c + dir * s) * q;
        tip.color = colour;
        tip.entityId = id;
        tip.flags = render::kNoShadow;
        out.items.push_back(tip);
    };
    axis(Eigen::Vector3d::UnitX(), kGizmoX, {0.9f, 0.15f, 0.12f, 1.0f});
    axis(Eigen::Vector3d::UnitY(), kGizmoY, {0.15f, 0.75f, 0.2f, 1.0f});
    if (!robot) axis(Eigen::Vector3d::UnitZ(), kGizmoZ, {0.15f, 0.35f, 0.95f, 1.0f});
    // The yaw ring: a circle of beads around the centre in the horizontal plane.
    const int beads = 40;
    const double radius = 0.75 * s;
    for (int i = 0; i < beads; ++i) {
        const double a = 2.0 * std::numbers::pi * i / beads;
        render::DrawItem bead;
        bead.shape = render::Shape::sphere(0.018 * s + 0.003);
        bead.world_T_shape =
            Eigen::Translation3d(*c + Eigen::Vector3d(std::cos(a), std::sin(a), 0) * radius) *
            Eigen::Isometry3d::Identity();
        bead.color = {0.95f, 0.75f, 0.1f, 1.0f};
        bead.entityId = kGizmoYaw;
        bead.flags = render::kNoShadow;
        out.items.push_back(bead);
    }
}

void Viewport::buildFrame(render::DrawData& out) {
    out = render::DrawData{};
    out.camera = camera_;
    WorldDrawOptions options;
    for (Id id : doc_->selection())
        options.selected.insert(id);
    options.hovered = hovered_;
    options.highlightSurfaces = mode_ == Mode::SetGoal;
    if (drag_ == Drag::Move)
        for (const auto& g : grabbed_)
            options.unpickable.insert(g.id);
    // Pinned goal placements whose goal still stands, as ghosts.
    for (const auto& g : doc_->world().goals) {
        if (!g.pin) continue;
        if (const auto pose = doc_->pinnedWorldPose(toId(g.item())))
            options.ghosts.emplace_back(toId(g.item()), *pose);
    }
    if (optionsHook_) optionsHook_(options);
    buildWorldDraw(doc_->world(), robot_.get(), options, out);
    if (overlay_) overlay_(out);
    if (!showPaths_) out.polylines.clear();
    if (drag_ != Drag::Move) appendGizmo(out);
}

// ---- back ends -----------------------------------------------------------------------

void Viewport::renderGl(int width, int height, unsigned framebuffer) {
    if (!glRenderer_) return;
    render::DrawData frame;
    buildFrame(frame);
    glRenderer_->render(frame, {width, height, framebuffer});
}

bool Viewport::ensureSoftware(int width, int height) {
    if (!backendError_.isEmpty() && !soft_) return false;
    if (!soft_) {
        auto ctx = render::OffscreenContext::create(width, height);
        if (!ctx) {
            backendError_ = QString::fromStdString(ctx.error().format());
            emit message(tr("The 3-D view is unavailable: %1").arg(backendError_));
            return false;
        }
        soft_ = std::move(*ctx);
        render::RenderOptions options;
        options.shadowMapSize = 1024;
        auto r = render::Renderer::create(render::OffscreenContext::loader(), options);
        if (!r) {
            backendError_ = QString::fromStdString(r.error().format());
            soft_.reset();
            emit message(tr("The 3-D view is unavailable: %1").arg(backendError_));
            return false;
        }
        softRenderer_ = std::move(*r);
        return true;
    }
    if (!soft_->makeCurrent()) return false;
    if (soft_->width() != width || soft_->height() != height)
        return soft_->resize(width, height).has_value();
    return true;
}

void Viewport::paintEvent(QPaintEvent*) {
    if (glWidget_) return;
    QPainter p(this);
    const int w = std::max(1, width()), h = std::max(1, height());
    if (softDirty_ || softImage_.size() != QSize(w, h)) {
        if (ensureSoftware(w, h)) {
            render::DrawData frame;
            buildFrame(frame);
            softRenderer_->render(frame, {w, h, 0});
            const render::Image img = soft_->readImage();
            softImage_ = QImage(img.pixels.data(), img.width, img.height, img.width * 4,
                                QImage::Format_RGBA8888)
                             .copy();
            softDirty_ = false;
        }
    }
    if (softImage_.isNull()) {
        p.fillRect(rect(), QColor(0x30, 0x34, 0x3a));
        p.setPen(QColor(0xcc, 0xcc, 0xd4));
        p.drawText(rect().adjusted(20, 20, -20, -20), Qt::AlignCenter | Qt::TextWordWrap,
                   tr("The 3-D view cannot draw here:\n%1\n\nEditing works through the scene "
                      "tree and the properties.")
                       .arg(backendError_));
        return;
    }
    p.drawImage(rect(), softImage_);
}

void Viewport::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    softDirty_ = true;
    // Until the user moves the camera, keep the whole scene in view.
    if (!cameraTouched_) render::fitTo(camera_, sceneBox(), aspect());
}

std::optional<render::PickHit> Viewport::pickAt(const QPoint& pos) {
    render::DrawData frame;
    buildFrame(frame);
    if (glWidget_) {
        if (!glRenderer_) return std::nullopt;
        const qreal dpr = glWidget_->devicePixelRatioF();
        glWidget_->makeCurrent();
        auto hit = glRenderer_->pick(frame, int(width() * dpr), int(height() * dpr),
                                     int(pos.x() * dpr), int(pos.y() * dpr));
        glWidget_->doneCurrent();
        return hit;
    }
    if (!ensureSoftware(std::max(1, width()), std::max(1, height()))) return std::nullopt;
    return softRenderer_->pick(frame, width(), height(), pos.x(), pos.y());
}

QImage Viewport::renderImage(const QSize& size) {
    const int w = std::max(16, size.width()), h = std::max(16, size.height());
    if (glWidget_) {
        QImage img = glWidget_->grabFramebuffer();
        return img.size() == QSize(w, h)
                   ? img
                   : img.scaled(w, h, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    }
    if (!ensureSoftware(w, h)) return {};
    render::DrawData frame;
    const render::Camera saved = camera_;
    buildFrame(frame);
    softRenderer_->render(frame, {w, h, 0});
    const render::Image img = soft_->readImage();
    camera_ = saved;
    softDirty_ = true;
    return QImage(img.pixels.data(), img.width, img.height, img.width * 4, QImage::Format_RGBA8888)
        .copy();
}

// ---- interaction ---------------------------------------------------------------------

render::Ray Viewport::ray(const QPoint& pos) const {
    return render::pixelRay(camera_, pos.x() + 0.5, pos.y() + 0.5, std::max(1, width()),
                            std::max(1, height()));
}

void Viewport::updateHover(const QPoint& pos) {
    const auto hit = pickAt(pos);
    Id id = 0;
    QString name;
    if (hit && hit->entityId != 0 && hit->entityId != render::kFloorPickId) {
        id = hit->entityId;
        if (id == kRobotId)
            name = tr("robot start");
        else if (const auto* e = doc_->scene().find(toEntityId(id)))
            name = QString::fromStdString(e->name);
        else
            id = 0;
    }
    if (id != hovered_) {
        hovered_ = id;
        refresh();
    }
    emit hovered(name, hit.has_value(), hit ? hit->point : Eigen::Vector3d::Zero());
}

void Viewport::leaveEvent(QEvent*) {
    hoverTimer_.stop();
    if (hovered_ != 0) {
        hovered_ = 0;
        refresh();
    }
    emit hovered({}, false, Eigen::Vector3d::Zero());
}

void Viewport::mousePressEvent(QMouseEvent* event) {
    setFocus(Qt::MouseFocusReason);
    pressPos_ = lastPos_ = event->position().toPoint();
    pressMods_ = event->modifiers();
    if (event->button() == Qt::RightButton) {
        drag_ = (event->modifiers() & Qt::ShiftModifier) ? Drag::Pan : Drag::Orbit;
        return;
    }
    if (event->button() == Qt::MiddleButton) {
        drag_ = Drag::Pan;
        return;
    }
    if (event->button() != Qt::LeftButton) return;
    if (event->modifiers() & Qt::AltModifier) {
        drag_ = Drag::Orbit;
        return;
    }
    pressHit_ = pickAt(pressPos_);
    pressHandle_ = pressHit_ ? pressHit_->entityId : 0;
    // A press near an arrow grabs it even where the thin shaft covers no pixel.
    if (mode_ == Mode::Edit && !(pressHandle_ >= kGizmoX && pressHandle_ <= kGizmoYaw))
        if (const std::uint32_t h = gizmoHandleNear(pressPos_); h != 0) pressHandle_ = h;
    drag_ = Drag::Pending;
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    const QPoint d = pos - lastPos_;
    lastPos_ = pos;
    switch (drag_) {
    case Drag::None:
        hoverPos_ = pos;
        hoverTimer_.start();
        return;
    case Drag::Orbit:
        cameraTouched_ = true;
        render::orbit(camera_, -d.x() * 0.008, d.y() * 0.008);
        refresh();
        return;
    case Drag::Pan:
        cameraTouched_ = true;
        render::pan(camera_, d.x(), d.y(), std::max(1, height()));
        refresh();
        return;
    case Drag::Pending:
        if ((pos - pressPos_).manhattanLength() < 4) return;
        if (mode_ == Mode::Edit) {
            const std::uint32_t h = pressHandle_;
            const bool onSelected = doc_->isSelected(h);
            if (h == kGizmoX || h == kGizmoY || h == kGizmoZ || h == kGizmoYaw || onSelected) {
                beginDrag(pressPos_, h);
            } else if (h != 0 && h != render::kFloorPickId &&
                       (h == kRobotId || doc_->scene().contains(toEntityId(h)))) {
                // Dragging an unselected entity selects it and moves it.
                doc_->setSelection({h});
                beginDrag(pressPos_, h);
            } else if (h == 0 || h == render::kFloorPickId) {
                drag_ = Drag::Band;
                if (!band_) band_ = new QRubberBand(QRubberBand::Rectangle, this);
                band_->raise();
                band_->setGeometry(QRect(pressPos_, pos).normalized());
                band_->show();
                return;
            } else {
                drag_ = Drag::Orbit;
            }
        } else {
            drag_ = Drag::Orbit;
        }
        if (drag_ == Drag::Orbit) return;
        [[fallthrough]];
    case Drag::Band:
        if (band_) band_->setGeometry(QRect(pressPos_, pos).normalized());
        return;
    case Drag::Move:
    case Drag::Axis:
    case Drag::Yaw: dragTo(pos); return;
    }
}

std::optional<QPointF> Viewport::toWidget(const Eigen::Vector3d& world) const {
    const Eigen::Vector4d clip =
        camera_.projection(aspect()) * camera_.view() * world.homogeneous();
    if (clip.w() <= 1e-9) return std::nullopt; // behind the camera
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return QPointF((ndc.x() * 0.5 + 0.5) * width(), (1.0 - (ndc.y() * 0.5 + 0.5)) * height());
}

void Viewport::selectInBand(const QRect& band, bool additive) {
    QVector<Id> ids = additive ? doc_->selection() : QVector<Id>{};
    auto take = [&](Id id, const Eigen::Vector3d& centre) {
        const auto px = toWidget(centre);
        if (px && band.contains(px->toPoint()) && !ids.contains(id)) ids.push_back(id);
    };
    const world::Scene& scene = doc_->scene();
    scene.forEach([&](const world::Entity& e) {
        const geometry::Aabb b = scene.worldAabb(e.id);
        if (!b.empty()) take(toId(e.id), b.centre());
    });
    const auto& r = doc_->world().robot;
    take(kRobotId, Eigen::Vector3d(r.x, r.y, 0.5));
    doc_->setSelection(ids);
    emit message(tr("%n selected", nullptr, int(ids.size())));
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    const Drag was = drag_;
    drag_ = Drag::None;
    if (was == Drag::Move || was == Drag::Axis || was == Drag::Yaw) {
        drag_ = was;
        endDrag();
        drag_ = Drag::None;
        refresh();
        return;
    }
    if (was == Drag::Band) {
        if (band_) band_->hide();
        selectInBand(QRect(pressPos_, event->position().toPoint()).normalized(),
                     pressMods_ & (Qt::ControlModifier | Qt::ShiftModifier));
        return;
    }
    if (was != Drag::Pending || event->button() != Qt::LeftButton) return;
    // A click.
    const std::uint32_t h = pressHandle_;
    const bool entity = h != 0 && h != render::kFloorPickId && h < kGizmoX;
    if (mode_ == Mode::SetGoal) {
        if (pressHit_)
            emit goalClicked(entity || h == kRobotId ? h : 0, pressHit_->point, pressMods_);
        return;
    }
    if (h >= kGizmoX && h <= kGizmoYaw) return;
    const bool additive = pressMods_ & (Qt::ControlModifier | Qt::ShiftModifier);
    if (!entity && h != kRobotId) {
        if (!additive) doc_->setSelection({});
        return;
    }
    if (additive)
        doc_->toggleSelected(h);
    else
        doc_->setSelection({h});
}

void Viewport::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    cameraTouched_ = true;
    render::zoom(camera_, std::pow(0.88, steps));
    refresh();
}

void Viewport::beginDrag(const QPoint& pos, std::uint32_t handle) {
    grabbed_.clear();
    for (Id id : doc_->selection()) {
        if (id == kRobotId) {
            const auto& r = doc_->world().robot;
            grabbed_.push_back({id, geometry::Pose::fromXyzYaw(r.x, r.y, 0.0, r.yaw), 0, {}});
        } else if (const auto* e = doc_->scene().find(toEntityId(id))) {
            grabbed_.push_back(
                {id, doc_->scene().globalPose(e->id), toId(e->parent), e->parentSurface});
        }
    }
    // Descendants follow their ancestors; moving both would move the child twice.
    std::erase_if(grabbed_, [&](const Grabbed& g) {
        if (g.id == kRobotId) return false;
        for (const auto& other : grabbed_)
            if (other.id != g.id && other.id != kRobotId &&
                doc_->scene().isAncestor(toEntityId(other.id), toEntityId(g.id)))
                return true;
        return false;
    });
    if (grabbed_.empty()) {
        drag_ = Drag::Orbit;
        return;
    }
    ++dragSerial_;
    const auto centre = gizmoCentre().value_or(Eigen::Vector3d::Zero());
    if (handle == kGizmoX || handle == kGizmoY || handle == kGizmoZ) {
        drag_ = Drag::Axis;
        dragOrigin_ = centre;
        dragAxis_ = handle == kGizmoX   ? Eigen::Vector3d::UnitX()
                    : handle == kGizmoY ? Eigen::Vector3d::UnitY()
                                        : Eigen::Vector3d::UnitZ();
        bool ok = false;
        dragStartParam_ = closestOnAxis(ray(pos), dragOrigin_, dragAxis_, &ok);
    } else if (handle == kGizmoYaw) {
        drag_ = Drag::Yaw;
        dragOrigin_ = centre;
        bool ok = false;
        const Eigen::Vector3d p = rayPlane(ray(pos), centre.z(), &ok);
        dragStartParam_ = std::atan2(p.y() - centre.y(), p.x() - centre.x());
    } else {
        drag_ = Drag::Move;
        dragOrigin_ = pressHit_ ? pressHit_->point : centre;
    }
    macroOpen_ = false;
}

QString Viewport::nameOf(Id id) const {
    if (id == kRobotId) return tr("robot start");
    const auto* e = doc_->scene().find(toEntityId(id));
    return e ? QString::fromStdString(e->name) : QString();
}

void Viewport::pushDragCommand(QUndoCommand* cmd) {
    // The macro opens with the first real change, so a click without motion leaves no step.
    if (!macroOpen_) {
        doc_->undoStack()->beginMacro(grabbed_.size() == 1
                                          ? tr("Move %1").arg(nameOf(grabbed_.front().id))
                                          : tr("Move %n entities", nullptr, int(grabbed_.size())));
        macroOpen_ = true;
    }
    doc_->undoStack()->push(cmd);
}

void Viewport::dragTo(const QPoint& pos) {
    if (grabbed_.empty()) return;
    const render::Ray r = ray(pos);
    const world::Scene& scene = doc_->scene();
    std::vector<MoveCommand::Change> changes;
    auto moveTo = [&](const Grabbed& g, const geometry::Pose& world_T_new) {
        if (g.id == kRobotId) {
            world::RobotStart start = doc_->world().robot;
            start.x = world_T_new.position.x();
            start.y = world_T_new.position.y();
            start.yaw = world_T_new.yaw();
            pushDragCommand(new RobotStartCommand(doc_, start, dragSerial_));
            return;
        }
        const auto* e = scene.find(toEntityId(g.id));
        if (!e) return;
        const geometry::Pose parent = scene.parentFramePose(e->parent, e->parentSurface);
        changes.push_back({g.id, e->local, parent.inverse() * world_T_new});
    };

    if (drag_ == Drag::Axis) {
        bool ok = false;
        double delta = closestOnAxis(r, dragOrigin_, dragAxis_, &ok) - dragStartParam_;
        if (!ok) return;
        if (gridSnap_) delta = snap(delta, kGridStep);
        for (const auto& g : grabbed_) {
            geometry::Pose p = g.world_T_start;
            p.position += delta * dragAxis_;
            moveTo(g, p);
        }
    } else if (drag_ == Drag::Yaw) {
        bool ok = false;
        const Eigen::Vector3d p = rayPlane(r, dragOrigin_.z(), &ok);
        if (!ok) return;
        double delta =
            std::atan2(p.y() - dragOrigin_.y(), p.x() - dragOrigin_.x()) - dragStartParam_;
        if (gridSnap_ || (QGuiApplication::keyboardModifiers() & Qt::ShiftModifier))
            delta = snap(delta, kYawStep);
        const geometry::Pose rot = geometry::Pose::fromXyzYaw(0, 0, 0, delta);
        for (const auto& g : grabbed_) {
            geometry::Pose moved = g.world_T_start;
            moved.position = dragOrigin_ + rot.rotate(g.world_T_start.position - dragOrigin_);
            moved.orientation = (rot.orientation * g.world_T_start.orientation).normalized();
            moveTo(g, moved);
        }
    } else {
        bool ok = false;
        const Eigen::Vector3d p = rayPlane(r, dragOrigin_.z(), &ok);
        if (!ok) return;
        Eigen::Vector3d delta = p - dragOrigin_;
        delta.z() = 0.0;
        const Grabbed& g0 = grabbed_.front();
        const auto* e0 = g0.id == kRobotId ? nullptr : scene.find(toEntityId(g0.id));
        // A single item snaps onto the support surface (or the floor) under the cursor.
        if (grabbed_.size() == 1 && e0 && e0->kind == world::EntityKind::Item) {
            const auto hit = pickAt(pos);
            if (hit && hit->entityId != 0 && hit->entityId < kGizmoX && hit->entityId != kRobotId) {
                const auto* owner = scene.find(toEntityId(hit->entityId));
                if (owner && !scene.isAncestor(e0->id, owner->id)) {
                    for (const auto& s : owner->surfaces) {
                        const auto sp = scene.surfacePose(owner->id, s.name);
                        if (!sp) continue;
                        Eigen::Vector3d local = sp->inverse() * hit->point;
                        if (std::abs(local.z()) > 0.03 ||
                            std::abs(local.x()) > s.sizeX / 2 + 1e-3 ||
                            std::abs(local.y()) > s.sizeY / 2 + 1e-3)
                            continue;
                        if (gridSnap_)
                            local.x() = snap(local.x(), kGridStep),
                            local.y() = snap(local.y(), kGridStep);
                        geometry::Pose target = g0.world_T_start;
                        target.position =
                            *sp * Eigen::Vector3d(local.x(), local.y(), world::restingOffset(*e0));
                        changes.clear();
                        moveTo(g0, target);
                        if (!changes.empty())
                            pushDragCommand(new MoveCommand(doc_, changes, dragSerial_));
                        snapOwner_ = toId(owner->id);
                        snapSurface_ = s.name;
                        emit hovered(tr("onto %1 (%2)")
                                         .arg(QString::fromStdString(owner->name),
                                              QString::fromStdString(s.name)),
                                     true, hit->point);
                        return;
                    }
                }
            }
            if (hit && hit->floor) {
                Eigen::Vector3d q = hit->point;
                if (gridSnap_) q.x() = snap(q.x(), kGridStep), q.y() = snap(q.y(), kGridStep);
                geometry::Pose target = g0.world_T_start;
                target.position = Eigen::Vector3d(q.x(), q.y(), world::restingOffset(*e0));
                changes.clear();
                moveTo(g0, target);
                if (!changes.empty()) pushDragCommand(new MoveCommand(doc_, changes, dragSerial_));
                snapOwner_ = 0;
                snapSurface_.clear();
                snapFloor_ = true;
                return;
            }
        }
        snapFloor_ = false;
        snapOwner_ = kNoSnap;
        for (const auto& g : grabbed_) {
            geometry::Pose moved = g.world_T_start;
            moved.position += delta;
            if (gridSnap_ && g.id != kRobotId &&
                scene.find(toEntityId(g.id))->parent == world::kWorld)
                moved.position.x() = snap(moved.position.x(), kGridStep),
                moved.position.y() = snap(moved.position.y(), kGridStep);
            moveTo(g, moved);
        }
    }
    if (!changes.empty()) pushDragCommand(new MoveCommand(doc_, std::move(changes), dragSerial_));
}

void Viewport::endDrag() {
    if (drag_ == Drag::Move && grabbed_.size() == 1 && grabbed_.front().id != kRobotId &&
        snapOwner_ != kNoSnap) {
        const Grabbed& g = grabbed_.front();
        const auto* e = doc_->scene().find(toEntityId(g.id));
        const std::string surface = snapOwner_ == 0 ? std::string() : snapSurface_;
        if (e && (toId(e->parent) != snapOwner_ || e->parentSurface != surface)) {
            const geometry::Pose world_T_item = doc_->scene().globalPose(e->id);
            const geometry::Pose frame =
                doc_->scene().parentFramePose(toEntityId(snapOwner_), surface);
            pushDragCommand(new PlaceOnSurfaceCommand(doc_, g.id, snapOwner_, surface,
                                                      frame.inverse() * world_T_item));
        }
    }
    if (macroOpen_) {
        doc_->undoStack()->endMacro();
        macroOpen_ = false;
    }
    grabbed_.clear();
    snapOwner_ = kNoSnap;
    snapSurface_.clear();
    snapFloor_ = false;
}

void Viewport::nudge(const Eigen::Vector3d& delta, double dYaw) {
    const auto sel = doc_->selection();
    if (sel.isEmpty()) return;
    if (lastNudge_.elapsed() > 800) ++nudgeSerial_;
    lastNudge_.restart();
    std::vector<MoveCommand::Change> changes;
    const geometry::Pose rot = geometry::Pose::fromXyzYaw(0, 0, 0, dYaw);
    for (Id id : sel) {
        if (id == kRobotId) {
            world::RobotStart r = doc_->world().robot;
            r.x += delta.x();
            r.y += delta.y();
            r.yaw = std::remainder(r.yaw + dYaw, 2 * std::numbers::pi);
            doc_->undoStack()->push(new RobotStartCommand(doc_, r, nudgeSerial_));
            continue;
        }
        const auto* e = doc_->scene().find(toEntityId(id));
        if (!e) continue;
        const geometry::Pose parent = doc_->scene().parentFramePose(e->parent, e->parentSurface);
        geometry::Pose world_T = doc_->scene().globalPose(e->id);
        world_T.position += delta;
        world_T.orientation = (rot.orientation * world_T.orientation).normalized();
        changes.push_back({id, e->local, parent.inverse() * world_T});
    }
    if (!changes.empty()) {
        const QString what = changes.size() == 1 ? nameOf(changes.front().id)
                                                 : tr("%n entities", nullptr, int(changes.size()));
        doc_->undoStack()->push(
            new MoveCommand(doc_, std::move(changes), nudgeSerial_, tr("Nudge %1").arg(what)));
    }
}

void Viewport::keyPressEvent(QKeyEvent* event) {
    const double step = (event->modifiers() & Qt::ShiftModifier) ? 0.1 : 0.01;
    // Arrow keys move in the view's ground directions, so "left" is left on screen.
    Eigen::Vector3d right = camera_.right();
    right.z() = 0;
    Eigen::Vector3d fwd = camera_.forward();
    fwd.z() = 0;
    if (right.norm() < 1e-6) right = Eigen::Vector3d::UnitX();
    if (fwd.norm() < 1e-6) fwd = camera_.up(), fwd.z() = 0;
    right.normalize();
    fwd.normalize();
    // Snap to the nearest world axis so nudges stay on a grid.
    auto axisOf = [](Eigen::Vector3d v) {
        Eigen::Index i = 0;
        v.cwiseAbs().maxCoeff(&i);
        Eigen::Vector3d a = Eigen::Vector3d::Zero();
        a[i] = v[i] > 0 ? 1.0 : -1.0;
        return a;
    };
    right = axisOf(right);
    fwd = axisOf(fwd);
    switch (event->key()) {
    case Qt::Key_Left: nudge(-step * right, 0); break;
    case Qt::Key_Right: nudge(step * right, 0); break;
    case Qt::Key_Up: nudge(step * fwd, 0); break;
    case Qt::Key_Down: nudge(-step * fwd, 0); break;
    case Qt::Key_PageUp: nudge(Eigen::Vector3d(0, 0, step), 0); break;
    case Qt::Key_PageDown: nudge(Eigen::Vector3d(0, 0, -step), 0); break;
    case Qt::Key_BracketLeft: nudge(Eigen::Vector3d::Zero(), kYawStep); break;
    case Qt::Key_BracketRight: nudge(Eigen::Vector3d::Zero(), -kYawStep); break;
    case Qt::Key_Escape:
        if (mode_ == Mode::SetGoal) {
            setMode(Mode::Edit);
            emit setGoalModeLeft();
            emit message(tr("Set-goal mode ended"));
        }
        doc_->setSelection({});
        break;
    default: QWidget::keyPressEvent(event); return;
    }
    event->accept();
}

} // namespace ts::widgets
