#include "editor/viewport/TriggerBoxTool.h"

#include "editor/model/Document.h"
#include "editor/model/LevelEdits.h"
#include "editor/viewport/SceneActors.h"
#include "editor/viewport/ViewportCamera.h"

#include <QMouseEvent>
#include <QTimer>

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>

namespace kage::studio::viewport {

TriggerBoxTool::TriggerBoxTool(ToolContext context, vtkRenderWindowInteractor& interactor,
                               vtkRenderer& renderer)
    : m_context(context) {
    m_representation = vtkSmartPointer<vtkBoxRepresentation>::New();
    m_representation->SetPlaceFactor(1.0);
    double unit[6] = {-1, 1, -1, 1, -1, 1};
    m_representation->PlaceWidget(unit);
    m_representation->GetOutlineProperty()->SetColor(1.0, 0.6, 0.1);
    m_widget = vtkSmartPointer<vtkBoxWidget2>::New();
    m_widget->SetInteractor(&interactor);
    m_widget->SetRepresentation(m_representation);
    m_widget->SetCurrentRenderer(&renderer);
    m_widget->SetScalingEnabled(false); // right drag is fly mode; faces resize
    vtkNew<vtkCallbackCommand> moved;
    moved->SetClientData(this);
    moved->SetCallback([](vtkObject*, unsigned long, void* tool, void*) {
        static_cast<TriggerBoxTool*>(tool)->moved();
    });
    m_widget->AddObserver(vtkCommand::InteractionEvent, moved);
    vtkNew<vtkCallbackCommand> released;
    released->SetClientData(this);
    released->SetCallback([](vtkObject*, unsigned long, void* tool, void*) {
        // After VTK has finished with the event: the edit re-places the widget.
        auto* self = static_cast<TriggerBoxTool*>(tool);
        QTimer::singleShot(0, &self->m_receiver, [self] { self->released(); });
    });
    m_widget->AddObserver(vtkCommand::EndInteractionEvent, released);
}

TriggerBoxTool::~TriggerBoxTool() {
    off();
}

void TriggerBoxTool::off() {
    m_widget->Off();
}

bool TriggerBoxTool::shown() const {
    return m_widget->GetEnabled();
}

bool TriggerBoxTool::sync(const QString& single) {
    const Entry* trigger = m_context.scene.find(single);
    bool box = trigger && trigger->trigger;
    if (box) {
        m_entity = single;
        place(*trigger);
        if (!m_widget->GetEnabled()) m_widget->On();
    } else if (m_widget->GetEnabled()) {
        m_widget->Off();
        m_entity.clear();
    }
    return box;
}

ToolAnswer TriggerBoxTool::mousePress(const QMouseEvent& event) {
    if (!m_widget->GetEnabled()) return ToolAnswer::Pass;
    glm::dvec2 at = m_context.camera.toDisplay(event.localPos());
    if (m_representation->ComputeInteractionState(int(at.x), int(at.y)) !=
        vtkBoxRepresentation::Outside)
        return ToolAnswer::ToVtk;
    return ToolAnswer::Pass;
}

std::optional<QPoint> TriggerBoxTool::handlePosition(int face) const {
    if (!m_widget->GetEnabled() || face < 0 || face > 5) return std::nullopt;
    vtkNew<vtkPolyData> data;
    m_representation->GetPolyData(data);
    double* p = data->GetPoint(8 + face);
    auto at = m_context.camera.project({p[0], p[1], p[2]});
    if (!at) return std::nullopt;
    return at->toPoint();
}

void TriggerBoxTool::place(const Entry& entry) {
    vtkNew<vtkTransform> t;
    t->Translate(entry.pose.position.x, entry.pose.position.y, entry.pose.position.z);
    glm::quat q = glm::normalize(entry.pose.rotation);
    float angle = glm::degrees(glm::angle(q));
    glm::vec3 axis = glm::axis(q);
    if (angle > 1e-4f) t->RotateWXYZ(angle, axis.x, axis.y, axis.z);
    t->Scale(std::max(entry.extents.x, 1e-3f), std::max(entry.extents.y, 1e-3f),
             std::max(entry.extents.z, 1e-3f));
    m_representation->SetTransform(t);
}

model::TriggerBox TriggerBoxTool::boxFromWidget() const {
    // The representation's points 8..13 are its face centres, 14 its centre.
    vtkNew<vtkPolyData> data;
    m_representation->GetPolyData(data);
    auto point = [&](int i) {
        double* p = data->GetPoint(i);
        return glm::vec3(float(p[0]), float(p[1]), float(p[2]));
    };
    return boxFromFaceCentres({point(8), point(9), point(10), point(11), point(12), point(13)},
                              point(14));
}

void TriggerBoxTool::moved() {
    if (!m_context.scene.find(m_entity)) return;
    m_context.scene.setTriggerBox(m_entity, boxFromWidget());
    m_context.host.syncOverlaysNow();
}

void TriggerBoxTool::released() {
    if (m_entity.isEmpty()) return;
    QString name = m_entity;
    model::TriggerBox box = boxFromWidget();
    // Keep the document's exact values for what the drag did not change.
    if (auto current = model::triggerBox(m_context.document, name))
        box = keepUnchanged(box, *current);
    model::setTriggerBox(m_context.document, name, box);
    m_context.scene.update(name);
    m_context.host.syncTools();
    m_context.host.requestRender();
}

} // namespace kage::studio::viewport
