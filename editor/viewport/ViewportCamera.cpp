#include "editor/viewport/ViewportCamera.h"

#include <QWidget>

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace kage::studio::viewport {

namespace {

/**
 * Camera moves only: middle drag orbits (Alt+left too), Shift+middle pans, the wheel zooms.
 * The viewport's tool controller handles left clicks, box selection, the gizmo, waypoints and
 * fly mode before VTK sees them. VTK's default keys (w wireframe, e/q exit, r reset, ...) are off.
 */
class CameraStyle : public vtkInteractorStyleTrackballCamera {
public:
    static CameraStyle* New();
    vtkTypeMacro(CameraStyle, vtkInteractorStyleTrackballCamera);

    void OnLeftButtonDown() override { // only reaches here with Alt held
        FindPokedRenderer(GetInteractor()->GetEventPosition()[0],
                          GetInteractor()->GetEventPosition()[1]);
        if (CurrentRenderer) StartRotate();
    }
    void OnLeftButtonUp() override { EndMotion(); }
    void OnMiddleButtonDown() override {
        FindPokedRenderer(GetInteractor()->GetEventPosition()[0],
                          GetInteractor()->GetEventPosition()[1]);
        if (!CurrentRenderer) return;
        if (GetInteractor()->GetShiftKey())
            StartPan();
        else
            StartRotate();
    }
    void OnMiddleButtonUp() override { EndMotion(); }
    void OnRightButtonDown() override {}
    void OnRightButtonUp() override {}
    void OnChar() override {}
    void OnKeyPress() override {}
    void OnKeyRelease() override {}

private:
    void EndMotion() {
        switch (State) {
        case VTKIS_ROTATE:
            EndRotate();
            break;
        case VTKIS_PAN:
            EndPan();
            break;
        default:
            break;
        }
    }
};
vtkStandardNewMacro(CameraStyle);

glm::dvec3 toD(const double* v) {
    return {v[0], v[1], v[2]};
}

} // namespace

ViewportCamera::ViewportCamera(QWidget& widget, vtkGenericOpenGLRenderWindow& window,
                               vtkRenderer& renderer)
    : m_widget(widget), m_window(window), m_renderer(renderer) {
    vtkNew<CameraStyle> style;
    style->SetDefaultRenderer(&m_renderer);
    m_window.GetInteractor()->SetInteractorStyle(style);
}

double ViewportCamera::pixelRatio() const {
    return m_widget.devicePixelRatioF();
}

int ViewportCamera::height() const {
    return m_window.GetSize()[1];
}

std::optional<QPointF> ViewportCamera::project(glm::dvec3 p) const {
    if (!inFront(p, eye(), focalPoint())) return std::nullopt;
    m_renderer.SetWorldPoint(p.x, p.y, p.z, 1.0);
    m_renderer.WorldToDisplay();
    double* display = m_renderer.GetDisplayPoint();
    glm::dvec2 at = displayToWidget({display[0], display[1]}, pixelRatio(), height());
    return QPointF(at.x, at.y);
}

glm::dvec2 ViewportCamera::toDisplay(QPointF at) const {
    return widgetToDisplay({at.x(), at.y()}, pixelRatio(), height());
}

Ray ViewportCamera::ray(QPointF at) const {
    glm::dvec2 display = toDisplay(at);
    glm::dvec4 nearPoint, farPoint;
    m_renderer.SetDisplayPoint(display.x, display.y, 0.0);
    m_renderer.DisplayToWorld();
    m_renderer.GetWorldPoint(&nearPoint[0]);
    m_renderer.SetDisplayPoint(display.x, display.y, 1.0);
    m_renderer.DisplayToWorld();
    m_renderer.GetWorldPoint(&farPoint[0]);
    return eyeRay(nearPoint, farPoint);
}

glm::dvec3 ViewportCamera::eye() const {
    return toD(m_renderer.GetActiveCamera()->GetPosition());
}

glm::dvec3 ViewportCamera::focalPoint() const {
    return toD(m_renderer.GetActiveCamera()->GetFocalPoint());
}

double ViewportCamera::distance() const {
    return m_renderer.GetActiveCamera()->GetDistance();
}

double ViewportCamera::viewAngle() const {
    return m_renderer.GetActiveCamera()->GetViewAngle();
}

void ViewportCamera::placeOverview() {
    m_renderer.ResetCamera();
    vtkCamera* camera = m_renderer.GetActiveCamera();
    double* focal = camera->GetFocalPoint();
    double distance = camera->GetDistance();
    camera->SetPosition(focal[0] + 0.35 * distance, focal[1] + 0.55 * distance,
                        focal[2] + 0.75 * distance);
    camera->SetViewUp(0, 1, 0);
    m_renderer.ResetCamera();
    camera->Dolly(1.6);
    m_renderer.ResetCameraClippingRange();
}

void ViewportCamera::frame(std::array<double, 6> bounds) {
    m_renderer.ResetCamera(bounds.data()); // keeps the view direction
    m_renderer.ResetCameraClippingRange();
}

void ViewportCamera::set(glm::dvec3 position, glm::dvec3 focalPoint, glm::dvec3 viewUp) {
    vtkCamera* camera = m_renderer.GetActiveCamera();
    camera->SetPosition(position.x, position.y, position.z);
    camera->SetFocalPoint(focalPoint.x, focalPoint.y, focalPoint.z);
    camera->SetViewUp(viewUp.x, viewUp.y, viewUp.z);
    camera->SetViewAngle(30);
    m_renderer.ResetCameraClippingRange();
}

void ViewportCamera::moveBy(glm::dvec3 move) {
    vtkCamera* camera = m_renderer.GetActiveCamera();
    glm::dvec3 eye = toD(camera->GetPosition()), focal = toD(camera->GetFocalPoint());
    camera->SetPosition(eye.x + move.x, eye.y + move.y, eye.z + move.z);
    camera->SetFocalPoint(focal.x + move.x, focal.y + move.y, focal.z + move.z);
    m_renderer.ResetCameraClippingRange();
}

void ViewportCamera::yaw(double degrees) {
    m_renderer.GetActiveCamera()->Yaw(degrees);
}

void ViewportCamera::pitchLevelled(double degrees) {
    vtkCamera* camera = m_renderer.GetActiveCamera();
    camera->Pitch(degrees);
    camera->SetViewUp(0, 1, 0);
    camera->OrthogonalizeViewUp();
    m_renderer.ResetCameraClippingRange();
}

void ViewportCamera::resetClippingRange() {
    m_renderer.ResetCameraClippingRange();
}

} // namespace kage::studio::viewport
