#include "editor/viewport/SceneViewport.h"

#include "editor/model/Document.h"

#include "runtime/core/Log.h"
#include "runtime/core/Property.h"
#include "runtime/geometry/MeshImport.h"

#include <QSurfaceFormat>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropPicker.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <functional>
#include <map>

namespace kage::studio::viewport {

namespace {

/** Trackball camera that also reports clicks (a press and release without a drag). */
class ClickStyle : public vtkInteractorStyleTrackballCamera {
public:
    static ClickStyle* New();
    vtkTypeMacro(ClickStyle, vtkInteractorStyleTrackballCamera);

    std::function<void(int x, int y, bool add)> onClick;

    void OnLeftButtonDown() override {
        GetInteractor()->GetEventPosition(m_press);
        vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
    }
    void OnLeftButtonUp() override {
        vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
        int* at = GetInteractor()->GetEventPosition();
        if (std::abs(at[0] - m_press[0]) <= 3 && std::abs(at[1] - m_press[1]) <= 3 && onClick)
            onClick(at[0], at[1], GetInteractor()->GetControlKey() || GetInteractor()->GetShiftKey());
    }

private:
    int m_press[2] = {0, 0};
};
vtkStandardNewMacro(ClickStyle);

/** Colours told apart on a dark background; each mesh file gets the next. */
const double kPalette[][3] = {{0.62, 0.60, 0.55}, {0.75, 0.38, 0.30}, {0.33, 0.52, 0.80},
                              {0.40, 0.68, 0.64}, {0.45, 0.66, 0.40}, {0.62, 0.48, 0.75}};
const double kHighlight[3] = {1.0, 0.55, 0.0}; // no palette colour is near it
const double kMarker[3] = {0.9, 0.9, 0.95};

QString qs(const std::string& text) { return QString::fromStdString(text); }

vtkSmartPointer<vtkPolyData> toPolyData(const geometry::Mesh& mesh) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        points->SetPoint(vtkIdType(i), mesh.positions[i].x, mesh.positions[i].y, mesh.positions[i].z);
    vtkNew<vtkCellArray> triangles;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
        vtkIdType ids[3] = {vtkIdType(mesh.indices[3 * t]), vtkIdType(mesh.indices[3 * t + 1]),
                            vtkIdType(mesh.indices[3 * t + 2])};
        triangles->InsertNextCell(3, ids);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    data->SetPolys(triangles);
    if (mesh.normals.size() == mesh.positions.size()) {
        vtkNew<vtkFloatArray> normals;
        normals->SetNumberOfComponents(3);
        normals->SetNumberOfTuples(vtkIdType(mesh.normals.size()));
        for (std::size_t i = 0; i < mesh.normals.size(); ++i)
            normals->SetTuple3(vtkIdType(i), mesh.normals[i].x, mesh.normals[i].y, mesh.normals[i].z);
        data->GetPointData()->SetNormals(normals);
    }
    return data;
}

} // namespace

struct SceneViewport::Impl {
    explicit Impl(model::Document& document) : document(document) {}

    /** One shared mapper (and vtkPolyData) per mesh file; null when the file could not be read. */
    struct LoadedMesh {
        vtkSmartPointer<vtkPolyDataMapper> mapper;
        int colour = 0;
    };
    struct Shown {
        vtkSmartPointer<vtkActor> actor;
        const double* colour = kMarker;
        bool hasMesh = false;
    };

    model::Document& document;
    QVTKOpenGLNativeWidget* widget = nullptr;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
    vtkSmartPointer<vtkRenderer> renderer;
    vtkSmartPointer<vtkPropPicker> picker;
    vtkSmartPointer<vtkPolyDataMapper> markerMapper;
    vtkSmartPointer<vtkActor> grid;
    std::map<std::string, LoadedMesh> meshes; // by resolved file
    std::map<QString, Shown> shown;            // by entity name
    std::map<vtkProp*, QString> names;
    bool rendered = false;
    bool cameraPlaced = false;

    const LoadedMesh* mesh(const std::string& assetPath) {
        std::string error;
        auto file = document.files().tryResolve(assetPath, &error);
        if (!file) {
            core::log(core::LogLevel::Warning, "studio", "mesh `" + assetPath + "`: " + error);
            return nullptr;
        }
        auto it = meshes.find(*file);
        if (it == meshes.end()) {
            core::Diagnostics diagnostics;
            LoadedMesh loaded;
            if (auto imported = geometry::importMesh(*file, diagnostics, assetPath)) {
                loaded.mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
                loaded.mapper->SetInputData(toPolyData(*imported));
                loaded.colour = int(meshes.size() % std::size(kPalette));
            } else {
                core::log(core::LogLevel::Warning, "studio", diagnostics.toString());
            }
            it = meshes.emplace(*file, loaded).first;
        }
        return it->second.mapper ? &it->second : nullptr;
    }

    /** The first component of a type an entity has, by name. */
    QString componentOfType(const std::vector<model::ComponentInfo>& components, const char* type) const {
        for (const model::ComponentInfo& c : components)
            if (c.typeName == QLatin1String(type)) return c.name;
        return {};
    }

    template <class T> T value(const QString& entity, const QString& component, const char* property, T fallback,
                               core::PropertyKind kind) const {
        auto parsed = core::parseValue(kind, document.valueText(entity, component, property).toStdString());
        return parsed && std::holds_alternative<T>(*parsed) ? std::get<T>(*parsed) : fallback;
    }

    /** Creates, updates or removes the actor of one entity from the document. */
    void update(const QString& name) {
        auto components = document.components(name);
        QString transform = componentOfType(components, "Transform");
        QString meshComponent = componentOfType(components, "Mesh");
        const LoadedMesh* loaded = nullptr;
        bool visible = true;
        if (!meshComponent.isEmpty()) {
            std::string asset = document.valueText(name, meshComponent, "mesh").toStdString();
            if (!asset.empty()) loaded = mesh(asset);
            visible = document.valueText(name, meshComponent, "visible") != "false";
        }
        auto existing = shown.find(name);
        if (transform.isEmpty()) { // nothing to place
            if (existing != shown.end()) remove(existing);
            return;
        }
        if (existing == shown.end()) {
            Shown s;
            s.actor = vtkSmartPointer<vtkActor>::New();
            renderer->AddActor(s.actor);
            names[s.actor] = name;
            existing = shown.emplace(name, s).first;
        }
        Shown& s = existing->second;
        s.hasMesh = loaded != nullptr;
        s.actor->SetMapper(loaded ? loaded->mapper.Get() : markerMapper.Get());
        s.colour = loaded ? kPalette[loaded->colour] : kMarker;
        s.actor->SetVisibility(visible);

        glm::vec3 position = value<glm::vec3>(name, transform, "position", glm::vec3(0), core::PropertyKind::Vec3);
        glm::quat rotation = value<glm::quat>(name, transform, "rotation", glm::quat(1, 0, 0, 0), core::PropertyKind::Quat);
        glm::vec3 scale = value<glm::vec3>(name, transform, "scale", glm::vec3(1), core::PropertyKind::Vec3);
        glm::mat4 m = glm::translate(glm::mat4(1), position) * glm::mat4_cast(glm::normalize(rotation)) *
                      glm::scale(glm::mat4(1), scale);
        vtkNew<vtkMatrix4x4> matrix;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, m[c][r]); // glm is column-major
        s.actor->SetUserMatrix(matrix);
        highlight(name);
    }

    void remove(std::map<QString, Shown>::iterator it) {
        renderer->RemoveActor(it->second.actor);
        names.erase(it->second.actor.Get());
        shown.erase(it);
    }

    void rebuild() {
        for (auto& [name, s] : shown) renderer->RemoveActor(s.actor);
        shown.clear();
        names.clear();
        for (const std::string& name : document.scene().entityNames()) update(qs(name));
    }

    void highlight(const QString& name) {
        auto it = shown.find(name);
        if (it == shown.end()) return;
        bool selected = document.selection().contains(name);
        vtkProperty* p = it->second.actor->GetProperty();
        p->SetColor(selected ? const_cast<double*>(kHighlight) : const_cast<double*>(it->second.colour));
        p->SetAmbient(selected ? 0.35 : 0.1);
        p->SetEdgeVisibility(selected);
        p->SetEdgeColor(1.0, 0.85, 0.5);
    }

    void placeCamera() {
        renderer->ResetCamera();
        vtkCamera* camera = renderer->GetActiveCamera();
        double* focal = camera->GetFocalPoint();
        double distance = camera->GetDistance();
        // A three-quarter view from the south, looking down on the level.
        camera->SetPosition(focal[0] + 0.35 * distance, focal[1] + 0.55 * distance, focal[2] + 0.75 * distance);
        camera->SetViewUp(0, 1, 0);
        renderer->ResetCamera();
        camera->Dolly(1.6);
        renderer->ResetCameraClippingRange();
        cameraPlaced = true;
    }

    void render() {
        if (widget->isVisible()) window->Render();
        else widget->update();
    }
};

SceneViewport::SceneViewport(model::Document& document, QWidget* parent)
    : QWidget(parent), m_impl(std::make_unique<Impl>(document)) {
    Impl& d = *m_impl;
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    d.widget = new QVTKOpenGLNativeWidget(this);
    d.widget->setObjectName("vtkView");
    layout->addWidget(d.widget);
    d.window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    d.widget->setRenderWindow(d.window);
    d.renderer = vtkSmartPointer<vtkRenderer>::New();
    d.renderer->GradientBackgroundOn();
    d.renderer->SetBackground(0.09, 0.10, 0.13);
    d.renderer->SetBackground2(0.22, 0.25, 0.32);
    d.window->AddRenderer(d.renderer);

    d.picker = vtkSmartPointer<vtkPropPicker>::New();
    vtkNew<ClickStyle> style;
    style->SetDefaultRenderer(d.renderer);
    style->onClick = [this](int x, int y, bool add) {
        Impl& d = *m_impl;
        QString name;
        if (d.picker->Pick(x, y, 0, d.renderer))
            if (auto it = d.names.find(d.picker->GetViewProp()); it != d.names.end()) name = it->second;
        QStringList selection = add ? d.document.selection() : QStringList();
        if (!name.isEmpty()) {
            if (add && selection.contains(name)) selection.removeAll(name);
            else selection << name;
        }
        d.document.setSelection(selection);
    };
    d.window->GetInteractor()->SetInteractorStyle(style);

    vtkNew<vtkSphereSource> marker;
    marker->SetRadius(0.25);
    marker->SetCenter(0, 0.25, 0);
    marker->Update();
    d.markerMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    d.markerMapper->SetInputData(marker->GetOutput());

    // A 1 m grid over 40 x 40 m, just above y = 0 so it is not hidden in a ground slab's top.
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20, 0.12, -20);
    plane->SetPoint1(20, 0.12, -20);
    plane->SetPoint2(-20, 0.12, 20);
    plane->SetResolution(40, 40);
    vtkNew<vtkPolyDataMapper> gridMapper;
    gridMapper->SetInputConnection(plane->GetOutputPort());
    d.grid = vtkSmartPointer<vtkActor>::New();
    d.grid->SetMapper(gridMapper);
    d.grid->GetProperty()->SetRepresentationToWireframe();
    d.grid->GetProperty()->SetColor(0.45, 0.5, 0.55);
    d.grid->GetProperty()->SetOpacity(0.5);
    d.grid->GetProperty()->LightingOff();
    d.grid->PickableOff();
    d.renderer->AddActor(d.grid);

    vtkNew<vtkCallbackCommand> rendered;
    rendered->SetClientData(this);
    rendered->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* viewport = static_cast<SceneViewport*>(self);
        viewport->m_impl->rendered = true;
        Q_EMIT viewport->frameRendered();
    });
    d.window->AddObserver(vtkCommand::EndEvent, rendered);

    connect(&document, &model::Document::opened, this, [this] {
        m_impl->rebuild();
        m_impl->placeCamera();
        m_impl->render();
    });
    connect(&document, &model::Document::entitiesChanged, this, [this] {
        m_impl->rebuild();
        m_impl->render();
    });
    connect(&document, &model::Document::entityChanged, this, [this](const QString& name) {
        m_impl->update(name);
        m_impl->render();
    });
    connect(&document, &model::Document::selectionChanged, this, [this] {
        for (auto& [name, s] : m_impl->shown) m_impl->highlight(name);
        m_impl->render();
    });
    if (document.isOpen()) {
        d.rebuild();
        d.placeCamera();
    }
}

SceneViewport::~SceneViewport() = default;

void SceneViewport::setDefaultSurfaceFormat() { QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat()); }

QWidget* SceneViewport::renderWidget() const { return m_impl->widget; }

QImage SceneViewport::grabFrame() { return m_impl->widget->grabFramebuffer(); }

bool SceneViewport::hasRendered() const { return m_impl->rendered; }

std::optional<QVector3D> SceneViewport::entityCentre(const QString& entity) const {
    auto it = m_impl->shown.find(entity);
    if (it == m_impl->shown.end()) return std::nullopt;
    double* b = it->second.actor->GetBounds();
    return QVector3D(float((b[0] + b[1]) / 2), float((b[2] + b[3]) / 2), float((b[4] + b[5]) / 2));
}

std::optional<QPoint> SceneViewport::entityScreenPosition(const QString& entity) const {
    auto centre = entityCentre(entity);
    if (!centre) return std::nullopt;
    vtkRenderer* renderer = m_impl->renderer;
    renderer->SetWorldPoint(centre->x(), centre->y(), centre->z(), 1.0);
    renderer->WorldToDisplay();
    double* display = renderer->GetDisplayPoint();
    // VTK's display origin is the bottom-left pixel of the framebuffer; Qt's is the top-left point.
    int* size = m_impl->window->GetSize();
    double ratio = m_impl->widget->devicePixelRatioF();
    return QPoint(int(display[0] / ratio), int((size[1] - 1 - display[1]) / ratio));
}

QString SceneViewport::entityAt(QPoint position) const {
    double ratio = m_impl->widget->devicePixelRatioF();
    int* size = m_impl->window->GetSize();
    if (!m_impl->picker->Pick(position.x() * ratio, size[1] - 1 - position.y() * ratio, 0, m_impl->renderer)) return {};
    auto it = m_impl->names.find(m_impl->picker->GetViewProp());
    return it == m_impl->names.end() ? QString() : it->second;
}

int SceneViewport::meshActorCount() const {
    int count = 0;
    for (const auto& [name, s] : m_impl->shown) count += s.hasMesh ? 1 : 0;
    return count;
}

int SceneViewport::loadedMeshCount() const {
    int count = 0;
    for (const auto& [file, mesh] : m_impl->meshes) count += mesh.mapper ? 1 : 0;
    return count;
}

bool SceneViewport::isHighlighted(const QString& entity) const {
    auto it = m_impl->shown.find(entity);
    if (it == m_impl->shown.end()) return false;
    double* c = it->second.actor->GetProperty()->GetColor();
    return c[0] == kHighlight[0] && c[1] == kHighlight[1] && c[2] == kHighlight[2];
}

QVector3D SceneViewport::cameraFocalPoint() const {
    double* f = m_impl->renderer->GetActiveCamera()->GetFocalPoint();
    return QVector3D(float(f[0]), float(f[1]), float(f[2]));
}

void SceneViewport::focusSelection() {
    Impl& d = *m_impl;
    double bounds[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
    bool any = false;
    for (const QString& name : d.document.selection()) {
        auto it = d.shown.find(name);
        if (it == d.shown.end()) continue;
        double* b = it->second.actor->GetBounds();
        for (int i = 0; i < 6; i += 2) {
            bounds[i] = std::min(bounds[i], b[i]);
            bounds[i + 1] = std::max(bounds[i + 1], b[i + 1]);
        }
        any = true;
    }
    if (!any) return;
    d.renderer->ResetCamera(bounds); // keeps the view direction
    d.renderer->ResetCameraClippingRange();
    d.render();
}

void SceneViewport::resetCamera() {
    m_impl->placeCamera();
    m_impl->render();
}

} // namespace kage::studio::viewport
