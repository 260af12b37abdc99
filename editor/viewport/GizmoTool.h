#pragma once

#include "editor/viewport/ViewportTool.h"

#include <QPoint>
#include <QPointF>
#include <QString>

#include <vtkSmartPointer.h>

#include <array>
#include <optional>
#include <utility>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace kage::studio::viewport {

/**
 * The transform gizmo on the selection: three handles (x red, y green, z blue) for the current
 * tool, arrows to translate, rings to rotate, cubes to scale. It is drawn over the scene by its
 * own renderer (layer 1) seen from a copy of the scene camera, a constant size on screen. A
 * press on a handle starts a drag; every selected entity follows it live (snapped to the grid,
 * angle and scale steps when snapping, Ctrl inverting it) and the release writes the poses as
 * one undo step.
 */
class GizmoTool : public ViewportTool {
public:
    GizmoTool(ToolContext context, vtkRenderer& sceneRenderer, vtkRenderer& gizmoRenderer);
    ~GizmoTool() override;

    ToolAnswer mousePress(const QMouseEvent& event) override;
    ToolAnswer mouseMove(const QMouseEvent& event) override;
    ToolAnswer mouseRelease(const QMouseEvent& event) override;

    bool dragging() const { return bool(m_drag); }
    /** Shows the gizmo on the first placed entity of the selection, unless the box widget is. */
    void sync(const QStringList& selection, bool boxWidgetShown);
    /** Keeps the gizmo a constant size on screen; called as each frame starts. */
    void fitToCamera();
    /** The handle of an axis on screen (its tip, or a point on its ring), when shown. */
    std::optional<QPoint> handlePosition(SceneViewport::Axis axis);

private:
    void makeHandles();
    /** The axis handle under a point, or -1. */
    int hit(QPointF at) const;
    void highlight(int axis);
    void drag(QPointF at, Qt::KeyboardModifiers modifiers);
    void release();

    struct Drag {
        GizmoGrab grab;
        std::vector<std::pair<QString, model::Pose>> start;
    };

    ToolContext m_context;
    vtkRenderer& m_sceneRenderer;
    vtkRenderer& m_gizmoRenderer;
    std::array<std::array<vtkSmartPointer<vtkActor>, 3>, 3> m_handles; // [tool][axis]
    bool m_shown = false;
    glm::dvec3 m_origin{0.0};
    double m_size = 1.0;
    std::optional<Drag> m_drag;
};

} // namespace kage::studio::viewport
