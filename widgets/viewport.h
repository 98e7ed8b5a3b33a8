// SPDX-License-Identifier: Apache-2.0
#pragma once

// The 3-D view. Draws through engine/render, either in a QOpenGLWidget (when the platform
// gives an OpenGL 3.3 core context) or, when it does not (offscreen platform without GL,
// remote sessions), through the engine's OSMesa context into an image painted by Qt.
// Set TS_VIEWPORT=software or =gl to force one.
//
// Mouse: left click selects (Ctrl/Shift: add/toggle), left drag from empty space or the floor
// draws a rubber band that selects every entity whose centre is inside (Ctrl/Shift: adds),
// left drag on a selected entity moves
// it over the floor or onto support surfaces (snap: it lands on the top and the surface's
// owner becomes its reference), gizmo handles constrain to an axis or rotate about z;
// right drag orbits, middle drag (or Shift+right) pans, the wheel zooms.
// Keys: arrows nudge (Shift ×10), PgUp/PgDn raise/lower, [ ] rotate 15°.

#include <functional>
#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include "document.h"
#include "render/camera.h"
#include "render/draw_data.h"
#include "render/renderer.h"
#include "world_draw.h"

class QOpenGLWidget;
class QRubberBand;
class QUndoCommand;

namespace ts::render {
class OffscreenContext;
}

namespace ts::widgets {

/// Gizmo handle ids in the pick buffer (never entity ids).
inline constexpr std::uint32_t kGizmoX = 0xFFFFFF01u;
inline constexpr std::uint32_t kGizmoY = 0xFFFFFF02u;
inline constexpr std::uint32_t kGizmoZ = 0xFFFFFF03u;
inline constexpr std::uint32_t kGizmoYaw = 0xFFFFFF04u;

class Viewport : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Edit, SetGoal };

    explicit Viewport(Document* doc, QWidget* parent = nullptr);
    ~Viewport() override;

    [[nodiscard]] render::Camera& camera() { return camera_; }
    [[nodiscard]] bool usesOpenGlWidget() const { return glWidget_ != nullptr; }
    /// "OpenGL (QOpenGLWidget): …" or "software (OSMesa): …" or why nothing draws.
    [[nodiscard]] QString backendDescription() const;
    [[nodiscard]] bool renderingAvailable() const;
    /// The robot model the view draws (null when it did not load: the silhouette stands in).
    [[nodiscard]] const robot::RobotModelPtr& robotModel() const { return robot_; }

    /// The entity (or gizmo handle, kRobotId, 0 for floor/background) under a widget pixel.
    [[nodiscard]] std::optional<render::PickHit> pickAt(const QPoint& pos);
    /// The gizmo handle (kGizmoX …) whose arrow passes within a few pixels of `pos`, 0 for
    /// none: the shafts are thin on screen, so they are grabbed by distance, not by pixel.
    [[nodiscard]] std::uint32_t gizmoHandleNear(const QPoint& pos) const;
    /// Length of the gizmo's arrows (m): sized to the selection and the camera distance.
    [[nodiscard]] double gizmoSize() const;
    /// Renders the current view at `size` into an image (PNG export, golden tests).
    [[nodiscard]] QImage renderImage(const QSize& size);

    /// Planning/animation hooks, called on every frame: `options` before the world is
    /// converted (hide what the animation replaces), `overlay` after (append items, paths,
    /// arrows, ghosts).
    using OptionsFn = std::function<void(WorldDrawOptions&)>;
    using OverlayFn = std::function<void(render::DrawData&)>;
    void setHooks(OptionsFn options, OverlayFn overlay);

    void setMode(Mode mode);
    [[nodiscard]] Mode mode() const { return mode_; }
    [[nodiscard]] bool gridSnap() const { return gridSnap_; }

public slots:
    void fitToScene();
    void setNamedView(render::NamedView view);
    void setGridSnap(bool on) { gridSnap_ = on; }
    void setShowPaths(bool on);
    void refresh();

signals:
    /// Status-bar text: the hovered entity's name and the world point under the cursor.
    void hovered(const QString& entity, bool hit, const Eigen::Vector3d& point);
    void message(const QString& text);
    /// Set-goal mode: the user clicked an entity at a world point (modifiers as in Qt).
    void goalClicked(quint32 id, const Eigen::Vector3d& point, Qt::KeyboardModifiers mods);
    /// Esc in set-goal mode: the view is back in edit mode; the owner unchecks its controls.
    void setGoalModeLeft();

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    friend class GlSurface;
    void buildFrame(render::DrawData& out);
    void appendGizmo(render::DrawData& out) const;
    bool ensureSoftware(int width, int height);
    void renderGl(int width, int height, unsigned framebuffer);
    [[nodiscard]] double aspect() const;
    [[nodiscard]] Eigen::AlignedBox3d sceneBox() const;
    void updateHover(const QPoint& pos);
    void beginDrag(const QPoint& pos, std::uint32_t handle);
    void dragTo(const QPoint& pos);
    void endDrag();
    void pushDragCommand(QUndoCommand* cmd);
    [[nodiscard]] QString nameOf(Id id) const;
    void nudge(const Eigen::Vector3d& delta, double dYaw);
    void selectInBand(const QRect& band, bool additive);
    [[nodiscard]] std::optional<QPointF> toWidget(const Eigen::Vector3d& world) const;
    [[nodiscard]] render::Ray ray(const QPoint& pos) const;
    [[nodiscard]] std::optional<Eigen::Vector3d> gizmoCentre() const;


    Document* doc_;
    render::Camera camera_;
    robot::RobotModelPtr robot_;
    OptionsFn optionsHook_;
    OverlayFn overlay_;
    Mode mode_ = Mode::Edit;
    bool gridSnap_ = false;
    bool showPaths_ = true;
    bool cameraTouched_ = false;
    Id hovered_ = 0;

    // Rendering back ends.
    QOpenGLWidget* glWidget_ = nullptr;
    std::unique_ptr<render::Renderer> glRenderer_;
    std::unique_ptr<render::OffscreenContext> soft_;
    std::unique_ptr<render::Renderer> softRenderer_;
    QImage softImage_;
    bool softDirty_ = true;
    QString backendError_;

    // Mouse interaction.
    enum class Drag { None, Pending, Orbit, Pan, Move, Axis, Yaw, Band };
    Drag drag_ = Drag::None;
    QPoint pressPos_, lastPos_;
    Qt::KeyboardModifiers pressMods_;
    std::uint32_t pressHandle_ = 0;
    std::optional<render::PickHit> pressHit_;
    Eigen::Vector3d dragOrigin_ = Eigen::Vector3d::Zero(); ///< world grab point / gizmo centre
    Eigen::Vector3d dragAxis_ = Eigen::Vector3d::UnitX();
    double dragStartParam_ = 0.0;
    struct Grabbed {
        Id id;
        geometry::Pose world_T_start;
        Id parent;
        std::string surface;
    };
    std::vector<Grabbed> grabbed_;
    static constexpr Id kNoSnap = 0xFFFFFFFEu;
    Id snapOwner_ = kNoSnap; ///< surface owner the dragged item snapped onto (0: floor)
    std::string snapSurface_;
    bool snapFloor_ = false;
    bool macroOpen_ = false;
    int dragSerial_ = 1 << 20;
    int nudgeSerial_ = 1 << 24;
    QElapsedTimer lastNudge_;
    QRubberBand* band_ = nullptr;
    QTimer hoverTimer_;
    QPoint hoverPos_;
};

} // namespace ts::widgets
