#include "editor/viewport/GizmoTool.h"

#include "editor/model/Document.h"
#include "editor/model/LevelEdits.h"
#include "editor/viewport/SceneActors.h"
#include "editor/viewport/ViewportCamera.h"
#include "editor/viewport/ViewportColours.h"

#include <QMouseEvent>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace kage::studio::viewport {

namespace {

using Tool = SceneViewport::Tool;
static_assert(int(Tool::Translate) == int(GizmoMode::Translate) &&
              int(Tool::Rotate) == int(GizmoMode::Rotate) &&
              int(Tool::Scale) == int(GizmoMode::Scale));

glm::dvec2 toGlm(QPointF p) {
    return {p.x(), p.y()};
}

vtkSmartPointer<vtkPolyData> line(glm::dvec3 from, glm::dvec3 to) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    vtkIdType ids[2] = {points->InsertNextPoint(from.x, from.y, from.z),
                        points->InsertNextPoint(to.x, to.y, to.z)};
    lines->InsertNextCell(2, ids);
    auto shaft = vtkSmartPointer<vtkPolyData>::New();
    shaft->SetPoints(points);
    shaft->SetLines(lines);
    return shaft;
}

/** A unit ring about x (rotate). */
vtkSmartPointer<vtkPolyData> ring() {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    const int n = 64;
    std::vector<vtkIdType> ids;
    for (int i = 0; i <= n; ++i) {
        double a = 2 * M_PI * i / n;
        ids.push_back(points->InsertNextPoint(0, std::cos(a), std::sin(a)));
    }
    lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
    auto shape = vtkSmartPointer<vtkPolyData>::New();
    shape->SetPoints(points);
    shape->SetLines(lines);
    return shape;
}

/** One handle along +x, a unit long: a ring (rotate), an arrow (translate), a cube (scale). */
vtkSmartPointer<vtkPolyData> handleShape(Tool tool) {
    vtkNew<vtkAppendPolyData> append;
    if (tool == Tool::Rotate) {
        append->AddInputData(ring());
    } else {
        append->AddInputData(line({0, 0, 0}, {1, 0, 0}));
        if (tool == Tool::Translate) {
            vtkNew<vtkConeSource> cone;
            cone->SetCenter(1.0, 0, 0);
            cone->SetDirection(1, 0, 0);
            cone->SetHeight(0.25);
            cone->SetRadius(0.08);
            cone->SetResolution(16);
            cone->Update();
            append->AddInputData(cone->GetOutput());
        } else {
            vtkNew<vtkCubeSource> cube;
            cube->SetCenter(1.0, 0, 0);
            cube->SetXLength(0.16);
            cube->SetYLength(0.16);
            cube->SetZLength(0.16);
            cube->Update();
            append->AddInputData(cube->GetOutput());
        }
    }
    append->Update();
    return append->GetOutput();
}

} // namespace

GizmoTool::GizmoTool(ToolContext context, vtkRenderer& sceneRenderer, vtkRenderer& gizmoRenderer)
    : m_context(context), m_sceneRenderer(sceneRenderer), m_gizmoRenderer(gizmoRenderer) {
    makeHandles();
}

GizmoTool::~GizmoTool() = default;

void GizmoTool::makeHandles() {
    for (int t = 0; t < 3; ++t) {
        auto shape = handleShape(Tool(t));
        for (int a = 0; a < 3; ++a) {
            vtkNew<vtkPolyDataMapper> mapper;
            mapper->SetInputData(shape);
            auto actor = vtkSmartPointer<vtkActor>::New();
            actor->SetMapper(mapper);
            actor->GetProperty()->SetColor(const_cast<double*>(kAxisColours[a]));
            actor->GetProperty()->SetLineWidth(3);
            actor->GetProperty()->LightingOff();
            actor->PickableOff();
            actor->VisibilityOff();
            if (a == 1) actor->SetOrientation(0, 0, 90);  // x → y
            if (a == 2) actor->SetOrientation(0, -90, 0); // x → z
            m_gizmoRenderer.AddActor(actor);
            m_handles[std::size_t(t)][std::size_t(a)] = actor;
        }
    }
}

void GizmoTool::fitToCamera() {
    if (!m_shown) return;
    m_size = gizmoWorldSize(glm::length(m_context.camera.eye() - m_origin),
                            m_context.camera.viewAngle());
    for (auto& handles : m_handles)
        for (auto& handle : handles) {
            handle->SetPosition(m_origin.x, m_origin.y, m_origin.z);
            handle->SetScale(m_size);
        }
    // Its own copy of the scene camera: its clipping range fits the gizmo, the scene's stays
    // the scene's.
    m_gizmoRenderer.GetActiveCamera()->DeepCopy(m_sceneRenderer.GetActiveCamera());
    m_gizmoRenderer.ResetCameraClippingRange();
}

void GizmoTool::sync(const QStringList& selection, bool boxWidgetShown) {
    m_shown = false;
    if (!boxWidgetShown && !m_drag)
        for (const QString& name : selection)
            if (const Entry* entry = m_context.scene.find(name)) {
                m_origin = glm::dvec3(entry->pose.position);
                m_shown = true;
                break;
            }
    if (m_drag) m_shown = true;
    for (int t = 0; t < 3; ++t)
        for (auto& handle : m_handles[std::size_t(t)])
            handle->SetVisibility(m_shown && t == int(m_context.settings.tool));
    fitToCamera();
}

int GizmoTool::hit(QPointF at) const {
    if (!m_shown) return -1;
    const ViewportCamera& camera = m_context.camera;
    auto screen = [&](glm::dvec3 p) -> std::optional<glm::dvec2> {
        auto q = camera.project(p);
        return q ? std::optional(toGlm(*q)) : std::nullopt;
    };
    int best = -1;
    double bestDistance = 9.0;
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 axis = axisVector(a);
        double distance = 1e300;
        if (m_context.settings.tool == Tool::Rotate) {
            glm::dvec3 u = axisVector((a + 1) % 3), v = axisVector((a + 2) % 3);
            std::optional<glm::dvec2> previous;
            for (int i = 0; i <= 48; ++i) {
                double angle = 2 * M_PI * i / 48;
                auto p = screen(m_origin + m_size * (std::cos(angle) * u + std::sin(angle) * v));
                if (p && previous)
                    distance = std::min(distance, segmentDistance(toGlm(at), *previous, *p));
                previous = p;
            }
        } else {
            auto p0 = screen(m_origin + axis * m_size * 0.2),
                 p1 = screen(m_origin + axis * m_size * 1.12);
            if (p0 && p1) distance = segmentDistance(toGlm(at), *p0, *p1);
        }
        if (distance < bestDistance) {
            bestDistance = distance;
            best = a;
        }
    }
    return best;
}

void GizmoTool::highlight(int active) {
    for (std::size_t a = 0; a < 3; ++a) {
        const double* c = kAxisColours[a];
        bool lit = int(a) == active;
        m_handles[std::size_t(m_context.settings.tool)][a]->GetProperty()->SetColor(
            lit ? 1.0 : c[0], lit ? 0.9 : c[1], lit ? 0.2 : c[2]);
    }
}

std::optional<QPoint> GizmoTool::handlePosition(SceneViewport::Axis axis) {
    if (!m_shown) return std::nullopt;
    fitToCamera();
    int a = int(axis);
    glm::dvec3 at = m_origin + axisVector(a) * m_size * 0.9;
    if (m_context.settings.tool == Tool::Rotate) // a point on the ring
        at = m_origin + axisVector((a + 1) % 3) * m_size;
    auto p = m_context.camera.project(at);
    if (!p) return std::nullopt;
    return p->toPoint();
}

ToolAnswer GizmoTool::mousePress(const QMouseEvent& event) {
    int axis = hit(event.localPos());
    if (axis < 0) return ToolAnswer::Pass;
    Drag drag;
    drag.grab = grabGizmo(axis, m_origin, m_context.camera.ray(event.localPos()));
    for (const QString& name : m_context.document.selection())
        if (const Entry* entry = m_context.scene.find(name))
            drag.start.emplace_back(name, entry->pose);
    m_drag = std::move(drag);
    highlight(axis);
    m_context.host.requestRender();
    return ToolAnswer::Handled;
}

ToolAnswer GizmoTool::mouseMove(const QMouseEvent& event) {
    if (!m_drag) return ToolAnswer::Pass;
    drag(event.localPos(), event.modifiers());
    return ToolAnswer::Handled;
}

ToolAnswer GizmoTool::mouseRelease(const QMouseEvent& event) {
    if (!m_drag) return ToolAnswer::Pass;
    drag(event.localPos(), event.modifiers());
    release();
    return ToolAnswer::Handled;
}

void GizmoTool::drag(QPointF at, Qt::KeyboardModifiers modifiers) {
    const Drag& drag = *m_drag;
    const ToolSettings& settings = m_context.settings;
    bool snapping = settings.snapEnabled(modifiers);
    Ray ray = m_context.camera.ray(at);
    for (const auto& [name, start] : drag.start) {
        if (!m_context.scene.find(name)) continue;
        auto pose = draggedPose(GizmoMode(int(settings.tool)), drag.grab, start, ray, m_size,
                                settings.steps, snapping);
        if (!pose) return; // the ray gives no answer: keep the last poses
        m_context.scene.setPose(name, *pose);
    }
    m_context.scene.markBatchesDirty();
    if (settings.tool == Tool::Translate && !drag.start.empty())
        if (const Entry* first = m_context.scene.find(drag.start.front().first))
            m_origin = glm::dvec3(first->pose.position);
    m_context.host.requestRender();
}

void GizmoTool::release() {
    Drag drag = std::move(*m_drag);
    m_drag.reset();
    highlight(-1);
    std::vector<std::pair<QString, model::Pose>> poses;
    for (const auto& [name, start] : drag.start)
        if (const Entry* entry = m_context.scene.find(name)) poses.emplace_back(name, entry->pose);
    static const char* const verbs[] = {"Move", "Rotate", "Scale"};
    QString what =
        poses.size() == 1 ? poses.front().first : QStringLiteral("%1 entities").arg(poses.size());
    model::setPoses(m_context.document, poses,
                    QStringLiteral("%1 %2").arg(verbs[int(m_context.settings.tool)], what));
    // Nothing pushed (a click on a handle): show the document's values again.
    for (const auto& [name, start] : drag.start)
        m_context.scene.update(name);
    m_context.host.syncTools();
    m_context.host.requestRender();
}

} // namespace kage::studio::viewport
