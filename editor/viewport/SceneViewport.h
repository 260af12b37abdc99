#pragma once

#include <QImage>
#include <QList>
#include <QPoint>
#include <QString>
#include <QVector3D>
#include <QWidget>

#include <memory>
#include <optional>

class QAction;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::viewport {

/**
 * The MIME type of a template dragged into the viewport (the asset browser starts such drags).
 * The payload is the template's package name in UTF-8, e.g. `Base/Guard`; the drop creates an
 * entity of it where the cursor meets the surface under it (or the ground plane y = 0), as one
 * undo step.
 */
inline constexpr const char* kTemplateMimeType = "application/x-kage-template";

/**
 * The 3D view of the open scene and its level tools (VTK in a QVTKOpenGLNativeWidget).
 *
 * Drawing: each entity with a Mesh shows its mesh (runtime/geometry, one vtkPolyData per mesh
 * file shared by every entity using it) placed by its Transform. Everything else is batched, one
 * actor per kind whatever the entity count: icons for lights (a diamond), sounds (a cone),
 * cameras (a pyramid facing the view direction), player starts (an arrow) and a small sphere for
 * other placed entities; trigger volumes as translucent boxes coloured by what sets them off
 * (player green, guards red, any yellow, tag violet); patrol routes as polylines with a handle
 * per waypoint, a closed loop with one-way arrows (circular), arrows both ways (oscillating), or a
 * post with a facing arrow (static); a magenta line from each guard to the routes it walks
 * (model::routesOfGuard); guards' sight cones and hearing radii (toggle; with more than 64 guards
 * only the selected ones' cones are filled, the others outlined). A ground grid.
 *
 * Cost: meshes are instanced, one actor per mesh file (vtkGlyph3DMapper), and picked by an exact
 * ray cast per instance; with 10,000 entities the scene has about 20 VTK props.
 *
 * Mouse and keys (in the view):
 * - left click selects (Shift or Ctrl adds/removes), a left drag draws a selection box;
 * - middle drag orbits (Alt+left too), Shift+middle pans, the wheel zooms;
 * - right button held: fly, looking with the mouse, W/A/S/D/Q/E move, the wheel sets the speed;
 * - W / E / R: translate / rotate / scale gizmo on the selection; drag an axis handle; snapping
 *   (grid, angle and scale steps) when the snap toggle is on, Ctrl while dragging inverts it;
 *   one undo step per drag;
 * - a selected trigger volume gets VTK's box widget: drag a face to resize, the centre to move,
 *   the box to rotate; one undo step per drag;
 * - a selected patrol route: drag a waypoint handle to move it, Ctrl+click on a segment inserts a
 *   waypoint there and elsewhere appends one, Del deletes the selected waypoint;
 * - F frames the selection (MainWindow's action calls focusSelection()).
 * No VTK type appears in this header.
 */
class SceneViewport : public QWidget {
    Q_OBJECT
public:
    enum class Tool { Translate, Rotate, Scale };
    enum class Axis { X = 0, Y = 1, Z = 2 };

    explicit SceneViewport(model::Document& document, QWidget* parent = nullptr);
    ~SceneViewport() override;

    /** The OpenGL format VTK needs; call before the QApplication is made (tests use it). */
    static void setDefaultSurfaceFormat();

    /** The widget VTK draws in (mouse events go there). */
    QWidget* renderWidget() const;
    /** The last rendered frame, read back from the GL framebuffer. */
    QImage grabFrame();
    /** True once a frame with the scene has been drawn. */
    bool hasRendered() const;

    /**
     * The viewport's actions: translate (W), rotate (E), scale (R) — an exclusive group — then
     * snapping, the guards' perception overlays and the LOD preview toggles. Their shortcuts work
     * while the focus is in the viewport; the main window may add them to its toolbar too.
     */
    QList<QAction*> toolActions() const;

    Tool tool() const;
    void setTool(Tool tool);
    bool snapping() const;
    void setSnapping(bool on);
    /** Translation snap in metres (default 0.5), rotation snap in degrees (15), scale snap (0.1).
     */
    double gridStep() const;
    void setGridStep(double metres);
    double angleStep() const;
    void setAngleStep(double degrees);
    double scaleStep() const;
    void setScaleStep(double step);

    bool perceptionOverlays() const;
    void setPerceptionOverlays(bool visible);

    /**
     * Colours each mesh entity by the LOD level it would use at `distance` metres from the
     * camera (green 0 = full mesh, yellow 1, orange 2, red 3) with a legend; nullopt ends it.
     */
    void setLodPreview(std::optional<double> distance);
    std::optional<double> lodPreview() const;
    /** The LOD level an entity is coloured by in the preview, or -1. */
    int previewLodLevel(const QString& entity) const;

    /** Where the centre of an entity's shape is, in renderWidget() coordinates, or nullopt. */
    std::optional<QPoint> entityScreenPosition(const QString& entity) const;
    /** Any world point in renderWidget() coordinates (nullopt behind the camera). */
    std::optional<QPoint> worldToScreen(const QVector3D& point) const;
    /** The entity drawn at a point of renderWidget(), or "". */
    QString entityAt(QPoint position) const;
    /** Entities drawn with a mesh (tests). */
    int meshActorCount() const;
    /** Distinct mesh files loaded (shared geometry; tests). */
    int loadedMeshCount() const;
    /** VTK props in the scene renderer: meshes plus the fixed batches (tests: batching). */
    int propCount() const;
    bool isHighlighted(const QString& entity) const;
    /** World-space centre of an entity's shape (its bounds), or nullopt. */
    std::optional<QVector3D> entityCentre(const QString& entity) const;
    /** Which icon an entity has: "light", "sound", "camera", "playerStart", "marker", or "". */
    QString iconKind(const QString& entity) const;

    /** The gizmo's handle for an axis (its tip), when the gizmo is shown (tests drive drags). */
    std::optional<QPoint> gizmoHandlePosition(Axis axis) const;
    /** The box widget's face handle (0..5: -x, +x, -y, +y, -z, +z) of the selected trigger volume.
     */
    std::optional<QPoint> triggerHandlePosition(int face) const;
    bool boxWidgetShown() const;
    /** A waypoint of a route entity on screen. */
    std::optional<QPoint> waypointPosition(const QString& route, int index) const;
    /** The waypoint picked on the selected route, or -1. */
    int selectedWaypoint() const;

    bool isFlying() const;
    double flySpeed() const;

    /** Where the camera looks (tests: F frames the selection). */
    QVector3D cameraFocalPoint() const;
    QVector3D cameraPosition() const;
    /** Places the camera exactly (fixed views: image baselines, documentation). */
    void setCamera(const QVector3D& position, const QVector3D& focalPoint,
                   const QVector3D& viewUp = {0, 1, 0});

public Q_SLOTS:
    /** Draws the current document and camera at once (edits otherwise draw at the next event loop
     * turn). */
    void renderNow();
    void focusSelection();
    void resetCamera();

Q_SIGNALS:
    void frameRendered();
    void toolChanged(Tool tool);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace kage::studio::viewport
