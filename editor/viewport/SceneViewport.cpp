#include "editor/viewport/SceneViewport.h"

#include "editor/model/Document.h"
#include "editor/model/LevelEdits.h"

#include "runtime/core/Log.h"
#include "runtime/core/Property.h"
#include "runtime/core/Text.h"
#include "runtime/geometry/MeshImport.h"

#include <QAction>
#include <QActionGroup>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QRubberBand>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <QWheelEvent>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAppendPolyData.h>
#include <vtkArrowSource.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellLocator.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGlyph3D.h>
#include <vtkGlyph3DMapper.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <utility>

namespace kage::studio::viewport {

namespace {

using Tool = SceneViewport::Tool;

/**
 * Camera moves only: middle drag orbits (Alt+left too), Shift+middle pans, the wheel zooms.
 * The viewport's event filter handles left clicks, box selection, the gizmo, waypoints and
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

/** Colours told apart on a dark background; each mesh file gets the next. */
const double kPalette[][3] = {{0.62, 0.60, 0.55}, {0.75, 0.38, 0.30}, {0.33, 0.52, 0.80},
                              {0.40, 0.68, 0.64}, {0.45, 0.66, 0.40}, {0.62, 0.48, 0.75}};
const double kHighlight[3] = {1.0, 0.55, 0.0}; // no palette colour is near it
const double kLodColours[4][3] = {
    {0.30, 0.80, 0.35}, {0.92, 0.85, 0.25}, {0.95, 0.52, 0.15}, {0.88, 0.20, 0.20}};
const unsigned char kSelected[3] = {255, 140, 0};

enum class Kind { Mesh, Marker, Light, Sound, Camera, PlayerStart };
constexpr int kIconKinds = 5; // Marker .. PlayerStart
const char* const kKindNames[] = {"mesh", "marker", "light", "sound", "camera", "playerStart"};
const unsigned char kIconColours[kIconKinds][3] = {
    {225, 225, 240}, {255, 220, 90}, {90, 210, 230}, {170, 190, 255}, {110, 230, 120}};

QString qs(const std::string& text) {
    return QString::fromStdString(text);
}
std::string ss(const QString& text) {
    return text.toStdString();
}

vtkSmartPointer<vtkPolyData> toPolyData(const geometry::Mesh& mesh) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(vtkIdType(mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        points->SetPoint(vtkIdType(i), mesh.positions[i].x, mesh.positions[i].y,
                         mesh.positions[i].z);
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
            normals->SetTuple3(vtkIdType(i), mesh.normals[i].x, mesh.normals[i].y,
                               mesh.normals[i].z);
        data->GetPointData()->SetNormals(normals);
    }
    return data;
}

glm::mat4 poseMatrix(const model::Pose& p) {
    return glm::translate(glm::mat4(1), p.position) * glm::mat4_cast(glm::normalize(p.rotation)) *
           glm::scale(glm::mat4(1), p.scale);
}

glm::dvec3 toD(const double* v) {
    return {v[0], v[1], v[2]};
}

/** Growing polydata: points, lines, polygons and a colour per cell. */
struct Batch {
    vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
    vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
    vtkSmartPointer<vtkCellArray> polys = vtkSmartPointer<vtkCellArray>::New();
    std::vector<std::array<unsigned char, 3>> lineColours, polyColours;

    vtkIdType point(glm::vec3 p) { return points->InsertNextPoint(p.x, p.y, p.z); }
    void line(glm::vec3 a, glm::vec3 b, const unsigned char* c) {
        vtkIdType ids[2] = {point(a), point(b)};
        lines->InsertNextCell(2, ids);
        lineColours.push_back({c[0], c[1], c[2]});
    }
    void polyline(const std::vector<glm::vec3>& ps, const unsigned char* c) {
        if (ps.size() < 2) return;
        std::vector<vtkIdType> ids;
        for (glm::vec3 p : ps)
            ids.push_back(point(p));
        lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
        lineColours.push_back({c[0], c[1], c[2]});
    }
    void polygon(const std::vector<glm::vec3>& ps, const unsigned char* c) {
        std::vector<vtkIdType> ids;
        for (glm::vec3 p : ps)
            ids.push_back(point(p));
        polys->InsertNextCell(vtkIdType(ids.size()), ids.data());
        polyColours.push_back({c[0], c[1], c[2]});
    }
    /** An arrowhead at `tip` pointing along `direction` (in the ground plane). */
    void arrowhead(glm::vec3 tip, glm::vec3 direction, float size, const unsigned char* c) {
        direction.y = 0;
        if (glm::length(direction) < 1e-5f) return;
        direction = glm::normalize(direction);
        glm::vec3 side(-direction.z, 0, direction.x);
        line(tip, tip - direction * size + side * size * 0.6f, c);
        line(tip, tip - direction * size - side * size * 0.6f, c);
    }
    vtkSmartPointer<vtkPolyData> finish() {
        auto data = vtkSmartPointer<vtkPolyData>::New();
        data->SetPoints(points);
        data->SetLines(lines);
        data->SetPolys(polys);
        vtkNew<vtkUnsignedCharArray> colours;
        colours->SetNumberOfComponents(3);
        colours->SetName("colours");
        // VTK orders cells verts, lines, polys, strips.
        for (auto& c : lineColours)
            colours->InsertNextTypedTuple(c.data());
        for (auto& c : polyColours)
            colours->InsertNextTypedTuple(c.data());
        data->GetCellData()->SetScalars(colours);
        return data;
    }
};

vtkSmartPointer<vtkActor> batchActor(vtkRenderer* renderer) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->PickableOff();
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
    return actor;
}

void setBatch(vtkActor* actor, Batch& batch) {
    static_cast<vtkPolyDataMapper*>(actor->GetMapper())->SetInputData(batch.finish());
}

/** Closest approach of a ray (o, d) to the line (p, a): the line's parameter, or nullopt when
 * parallel. */
std::optional<double> lineParameter(glm::dvec3 p, glm::dvec3 a, glm::dvec3 o, glm::dvec3 d) {
    glm::dvec3 w = p - o;
    double A = glm::dot(a, a), B = glm::dot(a, d), C = glm::dot(d, d), D = glm::dot(a, w),
           E = glm::dot(d, w);
    double denominator = A * C - B * B;
    if (std::abs(denominator) < 1e-9 * A * C) return std::nullopt;
    return (B * E - C * D) / denominator;
}

std::optional<glm::dvec3> rayPlane(glm::dvec3 o, glm::dvec3 d, glm::dvec3 p, glm::dvec3 n) {
    double denominator = glm::dot(d, n);
    if (std::abs(denominator) < 1e-9) return std::nullopt;
    double t = glm::dot(p - o, n) / denominator;
    if (t < 0) return std::nullopt;
    return o + d * t;
}

double segmentDistance(QPointF p, QPointF a, QPointF b) {
    QPointF ab = b - a;
    double length2 = QPointF::dotProduct(ab, ab);
    double t = length2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    QPointF closest = a + t * ab;
    return std::hypot(p.x() - closest.x(), p.y() - closest.y());
}

} // namespace

struct SceneViewport::Impl {
    Impl(SceneViewport& self, model::Document& document) : self(self), document(document) {}

    /**
     * One mesh file: its vtkPolyData, drawn once per entity using it by ONE instanced actor
     * (vtkGlyph3DMapper: a position, quaternion, scale and colour per entity), and a cell
     * locator for exact picking in the mesh's own coordinates. No data when the file could not be
     * read.
     */
    struct LoadedMesh {
        vtkSmartPointer<vtkPolyData> data;
        vtkSmartPointer<vtkActor> actor;
        vtkSmartPointer<vtkCellLocator> locator; // built at the first pick
        std::array<double, 6> bounds{};
        int colour = 0;
    };
    /** What the view knows of one placed entity (one with a Transform). */
    struct Entry {
        Kind kind = Kind::Marker;
        model::Pose pose;
        LoadedMesh* mesh = nullptr; // drawn by the mesh's instanced actor; the rest is batched too
        model::LodSwitching lod;    // its Mesh's levels, read as the runtime reads them
        bool visible = true;
        bool selected = false;
        bool hasMesh = false; // a Mesh component (LOD levels), drawn or not
        // a guard (Agent): its perception, in the ground plane
        bool guard = false;
        float sightRadius = 0, halfAngle = 0, hearing = 0;
        QStringList routes;
        // a trigger volume
        bool trigger = false;
        glm::vec3 extents{1.0f};
        QString filter;
        // a patrol route
        QString routeComponent;
        ai::RouteType routeType = ai::RouteType::Circular;
        std::vector<ai::Waypoint> waypoints;
    };

    SceneViewport& self;
    model::Document& document;
    QVTKOpenGLNativeWidget* widget = nullptr;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
    vtkSmartPointer<vtkRenderer> renderer, gizmoRenderer;
    vtkSmartPointer<vtkActor> grid;
    std::map<std::string, LoadedMesh> meshes; // by resolved file
    std::map<QString, Entry> entries;         // by entity name
    bool rendered = false;
    bool batchesDirty = true, meshesDirty = true;
    bool openedRebuilt = false;
    bool renderPending = false;

    // batches: icons (one glyph actor per kind), triggers, routes, perception overlays
    std::array<vtkSmartPointer<vtkPolyData>, kIconKinds> iconSources;
    std::array<vtkSmartPointer<vtkActor>, kIconKinds> iconActors;
    vtkSmartPointer<vtkActor> triggerFaces, triggerEdges, routeLines, waypointHandles,
        perceptionFill, perceptionLines;
    vtkSmartPointer<vtkPolyData> handleSource;
    bool overlays = true;

    // tools
    Tool tool = Tool::Translate;
    bool snap = false;
    double gridStep = 0.5, angleStep = 15.0, scaleStep = 0.1;
    QActionGroup* toolGroup = nullptr;
    QAction *translateAction = nullptr, *rotateAction = nullptr, *scaleAction = nullptr,
            *snapAction = nullptr, *overlayAction = nullptr, *lodAction = nullptr;
    std::optional<double> lodDistance;
    std::array<vtkSmartPointer<vtkTextActor>, 5> legend;

    // gizmo: three handles per tool, drawn on top (layer 1)
    std::array<std::array<vtkSmartPointer<vtkActor>, 3>, 3> gizmo; // [tool][axis]
    bool gizmoShown = false;
    glm::dvec3 gizmoOrigin{0.0};
    double gizmoSize = 1.0;
    struct GizmoDrag {
        int axis = -1;
        glm::dvec3 origin;
        double startParameter = 0;
        glm::dvec3 startVector;
        std::vector<std::pair<QString, model::Pose>> start;
    };
    std::optional<GizmoDrag> gizmoDrag;

    // the trigger box widget
    vtkSmartPointer<vtkBoxWidget2> boxWidget;
    vtkSmartPointer<vtkBoxRepresentation> boxRepresentation;
    QString boxEntity;

    // waypoints
    int selectedWaypoint = -1;
    QString waypointRoute;
    struct WaypointDrag {
        int index = -1;
        std::vector<ai::Waypoint> start;
        bool moved = false;
    };
    std::optional<WaypointDrag> waypointDrag;

    // selection clicks and the rubber band
    std::optional<QPoint> pressAt;
    QRubberBand* rubberBand = nullptr;

    // fly mode
    bool flying = false;
    QPoint flyLast;
    std::set<int> flyKeys;
    double speed = 5.0; // metres per second
    QTimer flyTimer;
    QElapsedTimer flyClock;

    // --- reading the document -----------------------------------------------------------

    std::vector<std::pair<std::string, std::string>>
    componentsOf(const scene::SceneEntity& e) const {
        std::vector<std::pair<std::string, std::string>> result; // name, type
        if (!e.templateName.empty()) {
            core::Diagnostics ignored;
            if (const scene::ResolvedTemplate* resolved =
                    document.templates().resolve(e.templateName, ignored))
                for (const scene::ComponentDecl& c : resolved->components)
                    result.emplace_back(c.name, c.type);
        }
        for (const scene::SceneComponent& c : e.components)
            if (!c.type.empty()) result.emplace_back(c.name, c.type);
        return result;
    }

    std::string text(const scene::SceneEntity& e, const std::string& component,
                     const char* property) const {
        return scene::effectiveValueText(e, component, property, document.templates()).value_or("");
    }
    template <class T>
    T value(const scene::SceneEntity& e, const std::string& component, const char* property,
            T fallback, core::PropertyKind kind) const {
        auto parsed = core::parseValue(kind, text(e, component, property));
        return parsed && std::holds_alternative<T>(*parsed) ? std::get<T>(*parsed) : fallback;
    }
    float number(const scene::SceneEntity& e, const std::string& component, const char* property,
                 float fallback) const {
        auto parsed = core::parseDouble(text(e, component, property));
        return parsed ? float(*parsed) : fallback;
    }

    LoadedMesh* mesh(const std::string& assetPath) {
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
                loaded.data = toPolyData(*imported);
                loaded.data->GetBounds(loaded.bounds.data());
                loaded.colour = int(meshes.size() % std::size(kPalette));
                vtkNew<vtkGlyph3DMapper> mapper;
                mapper->SetSourceData(loaded.data);
                mapper->SetOrientationArray("orientation");
                mapper->SetOrientationModeToQuaternion();
                mapper->SetScaleArray("scale");
                mapper->SetScaleModeToScaleByVectorComponents();
                mapper->SetScaling(true);
                mapper->SetColorModeToDirectScalars();
                mapper->SetScalarModeToUsePointData();
                mapper->ScalarVisibilityOn();
                loaded.actor = vtkSmartPointer<vtkActor>::New();
                loaded.actor->SetMapper(mapper);
                loaded.actor->PickableOff(); // picked by our own ray cast (pickMesh)
                renderer->AddActor(loaded.actor);
            } else {
                core::log(core::LogLevel::Warning, "studio", diagnostics.toString());
            }
            it = meshes.emplace(*file, loaded).first;
        }
        return it->second.data ? &it->second : nullptr;
    }

    /** Creates, updates or removes what the view shows of one entity, from the document. */
    void update(const QString& name, const scene::SceneEntity* known = nullptr) {
        const scene::SceneEntity* e = known ? known : document.entity(name);
        auto existing = entries.find(name);
        auto components = e ? componentsOf(*e) : decltype(componentsOf(*e)){};
        auto find = [&](const char* type) -> std::string {
            for (const auto& [component, t] : components)
                if (t == type) return component;
            return {};
        };
        std::string transform = find("Transform");
        batchesDirty = true;
        if (!e || transform.empty()) { // nothing to place
            if (existing != entries.end()) remove(existing);
            return;
        }
        Entry& entry = existing != entries.end() ? existing->second : entries[name];
        entry.pose.position =
            value<glm::vec3>(*e, transform, "position", glm::vec3(0), core::PropertyKind::Vec3);
        entry.pose.rotation = value<glm::quat>(*e, transform, "rotation", glm::quat(1, 0, 0, 0),
                                               core::PropertyKind::Quat);
        entry.pose.scale =
            value<glm::vec3>(*e, transform, "scale", glm::vec3(1), core::PropertyKind::Vec3);
        entry.selected = document.selection().contains(name);

        LoadedMesh* loaded = nullptr;
        entry.visible = true;
        entry.lod = {};
        entry.hasMesh = false;
        std::string meshComponent = find("Mesh");
        if (!meshComponent.empty()) {
            entry.hasMesh = true;
            std::string asset = text(*e, meshComponent, "mesh");
            if (!asset.empty()) loaded = mesh(asset);
            entry.visible = text(*e, meshComponent, "visible") != "false";
            entry.lod = model::lodSwitching([&](const std::string& property) {
                return text(*e, meshComponent, property.c_str());
            });
        }
        if (loaded)
            entry.kind = Kind::Mesh;
        else if (!find("PlayerStart").empty())
            entry.kind = Kind::PlayerStart;
        else if (!find("Camera").empty())
            entry.kind = Kind::Camera;
        else if (!find("Light").empty())
            entry.kind = Kind::Light;
        else if (!find("SoundSource").empty())
            entry.kind = Kind::Sound;
        else
            entry.kind = Kind::Marker;

        if (entry.mesh || loaded) meshesDirty = true;
        entry.mesh = entry.kind == Kind::Mesh ? loaded : nullptr;

        std::string agent = find("Agent");
        entry.guard = !agent.empty();
        if (entry.guard) {
            entry.sightRadius = number(*e, agent, "sightRadius", 0);
            entry.halfAngle = number(*e, agent, "peripheralHalfAngle", 0);
            entry.hearing = model::hearingRadius(number(*e, agent, "hearingThreshold", 1));
            // What model::routesOfGuard finds, resolved when drawing: its own PatrolRoute, and the
            // entities its Agent's values name (`Route1`, `@Route1`, `@Route1.Route`).
            entry.routes.clear();
            if (!find("PatrolRoute").empty()) entry.routes << name;
            if (const scene::ComponentType* type =
                    document.registries().componentTypes.find("Agent"))
                for (const scene::PropertyDesc& property : type->properties) {
                    QString value = qs(text(*e, agent, property.name.c_str())).trimmed();
                    if (value.startsWith('@')) value = value.mid(1).section('.', 0, 0);
                    if (!value.isEmpty() && value != name && !entry.routes.contains(value))
                        entry.routes << value;
                }
        }
        std::string trigger = find("TriggerVolume");
        entry.trigger = !trigger.empty();
        if (entry.trigger) {
            entry.extents =
                value<glm::vec3>(*e, trigger, "extents", glm::vec3(1), core::PropertyKind::Vec3);
            entry.filter = qs(text(*e, trigger, "filter"));
        }
        std::string route = find("PatrolRoute");
        entry.routeComponent = qs(route);
        if (!route.empty()) {
            entry.routeType = model::routeType(document, name, entry.routeComponent);
            entry.waypoints = model::waypoints(document, name, entry.routeComponent);
        } else {
            entry.waypoints.clear();
        }
    }

    void remove(std::map<QString, Entry>::iterator it) {
        if (it->second.mesh) meshesDirty = true;
        entries.erase(it);
        batchesDirty = true;
    }

    void rebuild() {
        entries.clear();
        meshesDirty = true;
        for (const auto* list : {&document.scene().primary, &document.scene().entities})
            for (const scene::SceneEntity& e : *list)
                update(qs(e.name), &e);
        batchesDirty = true;
    }

    /** The LOD level the preview colours an entity by: the one the runtime draws (model::lodLevel).
     */
    int lodLevel(const Entry& entry) const {
        if (!entry.hasMesh || !lodDistance) return -1;
        return model::lodLevel(entry.lod, *lodDistance);
    }

    /** Mesh instances: per mesh file a position, quaternion (w x y z), scale and colour per entity.
     */
    void syncMeshes() {
        if (!meshesDirty) return;
        meshesDirty = false;
        struct Instances {
            vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
            vtkSmartPointer<vtkDoubleArray> orientation = vtkSmartPointer<vtkDoubleArray>::New();
            vtkSmartPointer<vtkDoubleArray> scale = vtkSmartPointer<vtkDoubleArray>::New();
            vtkSmartPointer<vtkUnsignedCharArray> colours =
                vtkSmartPointer<vtkUnsignedCharArray>::New();
            Instances() {
                orientation->SetNumberOfComponents(4);
                orientation->SetName("orientation");
                scale->SetNumberOfComponents(3);
                scale->SetName("scale");
                colours->SetNumberOfComponents(3);
                colours->SetName("colours");
            }
        };
        std::map<LoadedMesh*, Instances> groups;
        for (auto& [file, loaded] : meshes)
            if (loaded.data) groups[&loaded];
        for (const auto& [name, entry] : entries) {
            if (!entry.mesh || !entry.visible) continue;
            Instances& group = groups[entry.mesh];
            group.points->InsertNextPoint(entry.pose.position.x, entry.pose.position.y,
                                          entry.pose.position.z);
            glm::quat q = glm::normalize(entry.pose.rotation);
            group.orientation->InsertNextTuple4(q.w, q.x, q.y, q.z);
            group.scale->InsertNextTuple3(entry.pose.scale.x, entry.pose.scale.y,
                                          entry.pose.scale.z);
            const double* colour = kPalette[entry.mesh->colour];
            if (lodDistance)
                colour = kLodColours[std::clamp(lodLevel(entry), 0, 3)];
            else if (entry.selected)
                colour = kHighlight;
            unsigned char rgb[3] = {(unsigned char)(colour[0] * 255),
                                    (unsigned char)(colour[1] * 255),
                                    (unsigned char)(colour[2] * 255)};
            group.colours->InsertNextTypedTuple(rgb);
        }
        for (auto& [loaded, group] : groups) {
            vtkNew<vtkPolyData> input;
            input->SetPoints(group.points);
            input->GetPointData()->AddArray(group.orientation);
            input->GetPointData()->AddArray(group.scale);
            input->GetPointData()->SetScalars(group.colours);
            static_cast<vtkGlyph3DMapper*>(loaded->actor->GetMapper())->SetInputData(input);
            loaded->actor->SetVisibility(group.points->GetNumberOfPoints() > 0);
        }
    }

    /** An entity's mesh in the world: the bounds of its transformed box. */
    std::array<double, 6> worldBounds(const Entry& entry) const {
        std::array<double, 6> b{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
        const auto& l = entry.mesh->bounds;
        glm::mat4 m = poseMatrix(entry.pose);
        for (int i = 0; i < 8; ++i) {
            glm::vec3 p =
                glm::vec3(m * glm::vec4(l[i & 1 ? 1 : 0], l[i & 2 ? 3 : 2], l[i & 4 ? 5 : 4], 1));
            for (int k = 0; k < 3; ++k) {
                b[std::size_t(2 * k)] = std::min(b[std::size_t(2 * k)], double(p[k]));
                b[std::size_t(2 * k + 1)] = std::max(b[std::size_t(2 * k + 1)], double(p[k]));
            }
        }
        return b;
    }

    /** The nearest mesh an eye ray hits: the entity and the ray parameter (world units), exact per
     * triangle. */
    std::optional<std::pair<QString, double>> pickMesh(glm::dvec3 o, glm::dvec3 d,
                                                       const QString& ignore = {}) const {
        std::optional<std::pair<QString, double>> best;
        for (const auto& [name, entry] : entries) {
            if (!entry.mesh || !entry.visible || name == ignore) continue;
            glm::dmat4 inverse = glm::inverse(glm::dmat4(poseMatrix(entry.pose)));
            glm::dvec3 lo = glm::dvec3(inverse * glm::dvec4(o, 1)),
                       ld = glm::dvec3(inverse * glm::dvec4(d, 0));
            // The mesh's box first (slabs), then its triangles.
            const auto& b = entry.mesh->bounds;
            double t0 = 0, t1 = 1e300;
            bool miss = false;
            for (int k = 0; k < 3 && !miss; ++k) {
                if (std::abs(ld[k]) < 1e-15) {
                    miss = lo[k] < b[std::size_t(2 * k)] || lo[k] > b[std::size_t(2 * k + 1)];
                    continue;
                }
                double a = (b[std::size_t(2 * k)] - lo[k]) / ld[k],
                       c = (b[std::size_t(2 * k + 1)] - lo[k]) / ld[k];
                if (a > c) std::swap(a, c);
                t0 = std::max(t0, a);
                t1 = std::min(t1, c);
                miss = t0 > t1;
            }
            if (miss || (best && t0 > best->second)) continue;
            LoadedMesh& loaded = *entry.mesh;
            if (!loaded.locator) {
                loaded.locator = vtkSmartPointer<vtkCellLocator>::New();
                loaded.locator->SetDataSet(loaded.data);
                loaded.locator->BuildLocator();
            }
            double p1[3] = {lo.x + ld.x * t0, lo.y + ld.y * t0, lo.z + ld.z * t0};
            double p2[3] = {lo.x + ld.x * t1, lo.y + ld.y * t1, lo.z + ld.z * t1};
            double t = 0, x[3], pcoords[3];
            int subId = 0;
            if (!loaded.locator->IntersectWithLine(p1, p2, 1e-9, t, x, pcoords, subId)) continue;
            glm::dvec3 world =
                glm::dvec3(glm::dmat4(poseMatrix(entry.pose)) * glm::dvec4(x[0], x[1], x[2], 1));
            double along = glm::dot(world - o, d);
            if (!best || along < best->second) best = std::make_pair(name, along);
        }
        return best;
    }

    void selectionChanged() {
        QStringList selection = document.selection();
        for (auto& [name, entry] : entries) {
            bool selected = selection.contains(name);
            if (selected != entry.selected) {
                entry.selected = selected;
                if (entry.mesh) meshesDirty = true;                  // its instance's colour
                if (!entry.mesh || entry.guard) batchesDirty = true; // icons, boxes, routes, cones
            }
        }
        if (selection.size() != 1 || selection.front() != waypointRoute) {
            waypointRoute.clear();
            selectedWaypoint = -1;
        }
        syncTools();
    }

    /** Where an icon or marker sits: a little above the entity's position. */
    static glm::vec3 iconCentre(const Entry& entry) {
        return entry.pose.position + glm::vec3(0, 0.35f, 0);
    }

    std::optional<glm::vec3> centre(const QString& name) const {
        auto it = entries.find(name);
        if (it == entries.end()) return std::nullopt;
        if (it->second.mesh) {
            auto b = worldBounds(it->second);
            return glm::vec3(float((b[0] + b[1]) / 2), float((b[2] + b[3]) / 2),
                             float((b[4] + b[5]) / 2));
        }
        if (it->second.trigger) return it->second.pose.position;
        return iconCentre(it->second);
    }

    // --- batches ------------------------------------------------------------------------

    static const unsigned char* triggerColour(const QString& filter) {
        static const unsigned char player[3] = {90, 220, 120}, guards[3] = {235, 85, 80},
                                   any[3] = {235, 210, 80}, tag[3] = {180, 120, 240};
        if (filter == "guards") return guards;
        if (filter == "any") return any;
        if (filter == "tag") return tag;
        return player;
    }

    void syncBatches() {
        if (!batchesDirty) return;
        batchesDirty = false;
        // Icons: one glyph actor per kind; a point per entity, coloured per point, oriented by the
        // facing.
        std::array<vtkSmartPointer<vtkPoints>, kIconKinds> points;
        std::array<vtkSmartPointer<vtkUnsignedCharArray>, kIconKinds> colours;
        std::array<vtkSmartPointer<vtkFloatArray>, kIconKinds> directions;
        for (int k = 0; k < kIconKinds; ++k) {
            points[k] = vtkSmartPointer<vtkPoints>::New();
            colours[k] = vtkSmartPointer<vtkUnsignedCharArray>::New();
            colours[k]->SetNumberOfComponents(3);
            colours[k]->SetName("colours");
            directions[k] = vtkSmartPointer<vtkFloatArray>::New();
            directions[k]->SetNumberOfComponents(3);
            directions[k]->SetName("directions");
        }
        Batch triggers, routes, fill, rings;
        // Translucent cone fills overlap heavily in crowded levels (the software rasteriser pays
        // for every layer): past kFilledCones guards only the selected ones are filled, all are
        // outlined.
        constexpr int kFilledCones = 64;
        int guards = 0;
        for (const auto& [name, entry] : entries)
            guards += entry.guard ? 1 : 0;
        static const unsigned char link[3] = {230, 90, 230}, sight[3] = {250, 230, 120},
                                   hearing[3] = {110, 170, 255}, routeColour[3] = {80, 200, 255},
                                   selectedRoute[3] = {255, 170, 60};
        vtkNew<vtkPoints> handlePoints;
        vtkNew<vtkUnsignedCharArray> handleColours;
        handleColours->SetNumberOfComponents(3);
        handleColours->SetName("colours");
        for (const auto& [name, entry] : entries) {
            if (entry.kind != Kind::Mesh && !entry.trigger && entry.visible) {
                int k = int(entry.kind) - int(Kind::Marker);
                glm::vec3 c = iconCentre(entry);
                points[k]->InsertNextPoint(c.x, c.y, c.z);
                colours[k]->InsertNextTypedTuple(entry.selected ? kSelected : kIconColours[k]);
                glm::vec3 forward = glm::normalize(entry.pose.rotation) * glm::vec3(0, 0, -1);
                directions[k]->InsertNextTuple3(forward.x, forward.y, forward.z);
            }
            if (entry.trigger) {
                glm::mat4 m = glm::translate(glm::mat4(1), entry.pose.position) *
                              glm::mat4_cast(glm::normalize(entry.pose.rotation)) *
                              glm::scale(glm::mat4(1), entry.extents);
                std::array<glm::vec3, 8> corner;
                for (int i = 0; i < 8; ++i)
                    corner[i] =
                        glm::vec3(m * glm::vec4(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1, 1));
                const unsigned char* c = entry.selected ? kSelected : triggerColour(entry.filter);
                static const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                                {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
                for (const auto& f : faces)
                    triggers.polygon({corner[f[0]], corner[f[1]], corner[f[2]], corner[f[3]]}, c);
            }
            if (!entry.routeComponent.isEmpty() && !entry.waypoints.empty()) {
                const unsigned char* c = entry.selected ? selectedRoute : routeColour;
                std::vector<glm::vec3> line;
                for (const ai::Waypoint& w : entry.waypoints)
                    line.push_back(w.position + glm::vec3(0, 0.15f, 0));
                for (std::size_t i = 0; i < line.size(); ++i) {
                    handlePoints->InsertNextPoint(line[i].x, line[i].y, line[i].z);
                    bool picked = name == waypointRoute && int(i) == selectedWaypoint;
                    handleColours->InsertNextTypedTuple(picked ? kSelected : c);
                }
                if (entry.routeType == ai::RouteType::Static) {
                    // A post at the first waypoint with an arrow the way the guard faces there.
                    glm::vec3 base = line.front();
                    routes.line(base, base + glm::vec3(0, 1.6f, 0), c);
                    glm::vec3 facing = entry.waypoints.front().facing;
                    if (glm::length(facing) < 1e-5f)
                        facing = glm::normalize(entry.pose.rotation) * glm::vec3(0, 0, -1);
                    facing.y = 0;
                    if (glm::length(facing) > 1e-5f) {
                        glm::vec3 tip =
                            base + glm::vec3(0, 0.8f, 0) + glm::normalize(facing) * 1.5f;
                        routes.line(base + glm::vec3(0, 0.8f, 0), tip, c);
                        routes.arrowhead(tip, facing, 0.4f, c);
                    }
                } else {
                    bool loop = entry.routeType == ai::RouteType::Circular && line.size() > 2;
                    std::vector<glm::vec3> drawn = line;
                    if (loop) drawn.push_back(line.front());
                    routes.polyline(drawn, c);
                    for (std::size_t i = 0; i + 1 < drawn.size(); ++i) {
                        glm::vec3 a = drawn[i], b = drawn[i + 1], d = b - a;
                        if (loop) { // one way round
                            routes.arrowhead(a + d * 0.55f, d, 0.35f, c);
                        } else { // there and back: arrows both ways
                            routes.arrowhead(a + d * 0.62f, d, 0.35f, c);
                            routes.arrowhead(a + d * 0.38f, -d, 0.35f, c);
                        }
                    }
                }
            }
            if (entry.guard) {
                glm::vec3 at = entry.pose.position + glm::vec3(0, 0.14f, 0); // over the grid
                for (const QString& route : entry.routes) {
                    auto r = entries.find(route);
                    if (r == entries.end() || r->second.routeComponent.isEmpty() ||
                        r->second.waypoints.empty())
                        continue;
                    routes.line(entry.pose.position + glm::vec3(0, 1.0f, 0),
                                r->second.waypoints.front().position + glm::vec3(0, 0.15f, 0),
                                link);
                }
                if (overlays) {
                    glm::vec3 forward = glm::normalize(entry.pose.rotation) * glm::vec3(0, 0, -1);
                    forward.y = 0;
                    if (glm::length(forward) < 1e-5f) forward = glm::vec3(0, 0, -1);
                    forward = glm::normalize(forward);
                    float yaw = std::atan2(forward.x, -forward.z),
                          half = glm::radians(entry.halfAngle);
                    const int steps = 24;
                    std::vector<glm::vec3> fan{at}, arc;
                    for (int i = 0; i <= steps; ++i) {
                        float a = yaw - half + 2 * half * float(i) / steps;
                        glm::vec3 p =
                            at + entry.sightRadius * glm::vec3(std::sin(a), 0, -std::cos(a));
                        fan.push_back(p);
                        arc.push_back(p);
                    }
                    if (entry.sightRadius > 0 && half > 0) {
                        if (guards <= kFilledCones || entry.selected)
                            for (int i = 0; i < steps; ++i)
                                fill.polygon({at, fan[i + 2], fan[i + 1]}, sight);
                        std::vector<glm::vec3> outline{at};
                        outline.insert(outline.end(), arc.begin(), arc.end());
                        outline.push_back(at);
                        rings.polyline(outline, sight);
                    }
                    if (entry.hearing > 0) {
                        std::vector<glm::vec3> circle;
                        for (int i = 0; i <= 48; ++i) {
                            float a = 2 * float(M_PI) * float(i) / 48;
                            circle.push_back(at + entry.hearing *
                                                      glm::vec3(std::cos(a), 0, std::sin(a)));
                        }
                        rings.polyline(circle, hearing);
                    }
                }
            }
        }
        for (int k = 0; k < kIconKinds; ++k) {
            vtkNew<vtkPolyData> input;
            input->SetPoints(points[k]);
            input->GetPointData()->SetScalars(colours[k]);
            input->GetPointData()->SetVectors(directions[k]);
            vtkNew<vtkGlyph3D> glyphs;
            glyphs->SetInputData(input);
            glyphs->SetSourceData(iconSources[k]);
            glyphs->SetColorModeToColorByScalar();
            glyphs->SetScaleModeToDataScalingOff();
            bool oriented = k == int(Kind::Camera) - 1 || k == int(Kind::PlayerStart) - 1 ||
                            k == int(Kind::Sound) - 1;
            glyphs->SetOrient(oriented);
            glyphs->SetVectorModeToUseVector();
            glyphs->Update();
            auto* mapper = static_cast<vtkPolyDataMapper*>(iconActors[k]->GetMapper());
            mapper->SetInputData(glyphs->GetOutput());
        }
        setBatch(triggerFaces, triggers);
        triggerEdges->SetMapper(triggerFaces->GetMapper());
        setBatch(routeLines, routes);
        setBatch(perceptionFill, fill);
        setBatch(perceptionLines, rings);
        perceptionFill->SetVisibility(overlays);
        perceptionLines->SetVisibility(overlays);
        vtkNew<vtkPolyData> handles;
        handles->SetPoints(handlePoints);
        handles->GetPointData()->SetScalars(handleColours);
        vtkNew<vtkGlyph3D> glyphs;
        glyphs->SetInputData(handles);
        glyphs->SetSourceData(handleSource);
        glyphs->SetColorModeToColorByScalar();
        glyphs->SetScaleModeToDataScalingOff();
        glyphs->OrientOff();
        glyphs->Update();
        static_cast<vtkPolyDataMapper*>(waypointHandles->GetMapper())
            ->SetInputData(glyphs->GetOutput());
    }

    // --- projection and picking -----------------------------------------------------------

    double ratio() const { return widget->devicePixelRatioF(); }

    std::optional<QPointF> project(glm::dvec3 p) const {
        vtkCamera* camera = renderer->GetActiveCamera();
        glm::dvec3 eye = toD(camera->GetPosition()), focal = toD(camera->GetFocalPoint());
        if (glm::dot(p - eye, focal - eye) <= 0) return std::nullopt; // behind the camera
        renderer->SetWorldPoint(p.x, p.y, p.z, 1.0);
        renderer->WorldToDisplay();
        double* display = renderer->GetDisplayPoint();
        int* size = window->GetSize();
        // VTK's display origin is the bottom-left pixel of the framebuffer; Qt's is the top-left
        // point.
        return QPointF(display[0] / ratio(), (size[1] - 1 - display[1]) / ratio());
    }

    /** The ray through a point of the widget: origin (on the near plane) and unit direction. */
    std::pair<glm::dvec3, glm::dvec3> ray(QPointF at) const {
        int* size = window->GetSize();
        double x = at.x() * ratio(), y = size[1] - 1 - at.y() * ratio();
        double nearPoint[4], farPoint[4];
        renderer->SetDisplayPoint(x, y, 0.0);
        renderer->DisplayToWorld();
        renderer->GetWorldPoint(nearPoint);
        renderer->SetDisplayPoint(x, y, 1.0);
        renderer->DisplayToWorld();
        renderer->GetWorldPoint(farPoint);
        glm::dvec3 a(nearPoint[0] / nearPoint[3], nearPoint[1] / nearPoint[3],
                     nearPoint[2] / nearPoint[3]);
        glm::dvec3 b(farPoint[0] / farPoint[3], farPoint[1] / farPoint[3],
                     farPoint[2] / farPoint[3]);
        return {a, glm::normalize(b - a)};
    }

    /** Ray parameter where it enters a trigger's box, or nullopt. */
    static std::optional<double> rayBox(const Entry& entry, glm::dvec3 o, glm::dvec3 d) {
        glm::dquat q = glm::normalize(glm::dquat(entry.pose.rotation));
        glm::dquat inverse = glm::inverse(q);
        glm::dvec3 lo = inverse * (o - glm::dvec3(entry.pose.position)), ld = inverse * d;
        double t0 = -1e300, t1 = 1e300;
        for (int i = 0; i < 3; ++i) {
            double e = entry.extents[i];
            if (std::abs(ld[i]) < 1e-12) {
                if (std::abs(lo[i]) > e) return std::nullopt;
                continue;
            }
            double a = (-e - lo[i]) / ld[i], b = (e - lo[i]) / ld[i];
            if (a > b) std::swap(a, b);
            t0 = std::max(t0, a);
            t1 = std::min(t1, b);
        }
        if (t0 > t1 || t1 < 0) return std::nullopt;
        return std::max(t0, 0.0);
    }

    /** The surface point under the cursor: a mesh, else the ground plane y = 0, else 10 m ahead. */
    glm::dvec3 surfaceAt(QPointF at, const QString& ignore = {}) const {
        auto [o, d] = ray(at);
        if (auto hit = pickMesh(o, d, ignore)) return o + d * hit->second;
        if (auto ground = rayPlane(o, d, glm::dvec3(0), glm::dvec3(0, 1, 0))) return *ground;
        return o + d * 10.0;
    }

    /** The entity under a point: icons and waypoint handles first (small, within 10 px), then the
     * nearest surface. */
    QString pick(QPointF at) const {
        QString best;
        double bestDistance = 10.0;
        for (const auto& [name, entry] : entries) {
            if (!entry.visible) continue;
            if (entry.kind != Kind::Mesh && !entry.trigger)
                if (auto p = project(iconCentre(entry)))
                    if (double distance = std::hypot(p->x() - at.x(), p->y() - at.y());
                        distance < bestDistance) {
                        best = name;
                        bestDistance = distance;
                    }
            for (const ai::Waypoint& w : entry.waypoints)
                if (auto p = project(w.position + glm::vec3(0, 0.15f, 0)))
                    if (double distance = std::hypot(p->x() - at.x(), p->y() - at.y());
                        distance < bestDistance) {
                        best = name;
                        bestDistance = distance;
                    }
        }
        if (!best.isEmpty()) return best;
        auto [o, d] = ray(at);
        double nearest = 1e300;
        if (auto hit = pickMesh(o, d)) std::tie(best, nearest) = *hit;
        for (const auto& [name, entry] : entries)
            if (entry.trigger)
                if (auto t = rayBox(entry, o, d); t && *t < nearest) {
                    nearest = *t;
                    best = name;
                }
        return best;
    }

    // --- the gizmo ----------------------------------------------------------------------

    static vtkSmartPointer<vtkPolyData> gizmoShape(Tool tool) {
        vtkNew<vtkAppendPolyData> append;
        if (tool == Tool::Rotate) {
            vtkNew<vtkPoints> points;
            vtkNew<vtkCellArray> lines;
            const int n = 64;
            std::vector<vtkIdType> ids;
            for (int i = 0; i <= n; ++i) {
                double a = 2 * M_PI * i / n;
                ids.push_back(points->InsertNextPoint(0, std::cos(a), std::sin(a)));
            }
            lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
            vtkNew<vtkPolyData> ring;
            ring->SetPoints(points);
            ring->SetLines(lines);
            append->AddInputData(ring);
        } else {
            vtkNew<vtkPoints> points;
            vtkNew<vtkCellArray> lines;
            vtkIdType ids[2] = {points->InsertNextPoint(0, 0, 0), points->InsertNextPoint(1, 0, 0)};
            lines->InsertNextCell(2, ids);
            vtkNew<vtkPolyData> shaft;
            shaft->SetPoints(points);
            shaft->SetLines(lines);
            append->AddInputData(shaft);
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

    void makeGizmo() {
        static const double axisColour[3][3] = {
            {0.95, 0.25, 0.25}, {0.35, 0.9, 0.3}, {0.3, 0.5, 1.0}};
        for (int t = 0; t < 3; ++t) {
            auto shape = gizmoShape(Tool(t));
            for (int a = 0; a < 3; ++a) {
                vtkNew<vtkPolyDataMapper> mapper;
                mapper->SetInputData(shape);
                auto actor = vtkSmartPointer<vtkActor>::New();
                actor->SetMapper(mapper);
                actor->GetProperty()->SetColor(const_cast<double*>(axisColour[a]));
                actor->GetProperty()->SetLineWidth(3);
                actor->GetProperty()->LightingOff();
                actor->PickableOff();
                actor->VisibilityOff();
                if (a == 1) actor->SetOrientation(0, 0, 90);  // x → y
                if (a == 2) actor->SetOrientation(0, -90, 0); // x → z
                gizmoRenderer->AddActor(actor);
                gizmo[t][a] = actor;
            }
        }
    }

    static glm::dvec3 axisVector(int axis) {
        glm::dvec3 v(0.0);
        v[axis] = 1.0;
        return v;
    }

    /** Keeps the gizmo a constant size on screen; called as each frame starts. */
    void sizeGizmo() {
        if (!gizmoShown) return;
        vtkCamera* camera = renderer->GetActiveCamera();
        double distance = glm::length(toD(camera->GetPosition()) - gizmoOrigin);
        gizmoSize =
            std::max(1e-3, distance * std::tan(glm::radians(camera->GetViewAngle() / 2)) * 0.28);
        for (int t = 0; t < 3; ++t)
            for (int a = 0; a < 3; ++a) {
                gizmo[t][a]->SetPosition(gizmoOrigin.x, gizmoOrigin.y, gizmoOrigin.z);
                gizmo[t][a]->SetScale(gizmoSize);
            }
        // Its own copy of the scene camera: its clipping range fits the gizmo, the scene's stays
        // the scene's.
        gizmoRenderer->GetActiveCamera()->DeepCopy(renderer->GetActiveCamera());
        gizmoRenderer->ResetCameraClippingRange();
    }

    /** The axis handle under a point, or -1. */
    int gizmoHit(QPointF at) const {
        if (!gizmoShown) return -1;
        int best = -1;
        double bestDistance = 9.0;
        for (int a = 0; a < 3; ++a) {
            glm::dvec3 axis = axisVector(a);
            double distance = 1e300;
            if (tool == Tool::Rotate) {
                glm::dvec3 u = axisVector((a + 1) % 3), v = axisVector((a + 2) % 3);
                std::optional<QPointF> previous;
                for (int i = 0; i <= 48; ++i) {
                    double angle = 2 * M_PI * i / 48;
                    auto p = project(gizmoOrigin +
                                     gizmoSize * (std::cos(angle) * u + std::sin(angle) * v));
                    if (p && previous)
                        distance = std::min(distance, segmentDistance(at, *previous, *p));
                    previous = p;
                }
            } else {
                auto p0 = project(gizmoOrigin + axis * gizmoSize * 0.2),
                     p1 = project(gizmoOrigin + axis * gizmoSize * 1.12);
                if (p0 && p1) distance = segmentDistance(at, *p0, *p1);
            }
            if (distance < bestDistance) {
                bestDistance = distance;
                best = a;
            }
        }
        return best;
    }

    void showGizmoAxis(int active) {
        static const double axisColour[3][3] = {
            {0.95, 0.25, 0.25}, {0.35, 0.9, 0.3}, {0.3, 0.5, 1.0}};
        for (int a = 0; a < 3; ++a)
            gizmo[int(tool)][a]->GetProperty()->SetColor(a == active ? 1.0 : axisColour[a][0],
                                                         a == active ? 0.9 : axisColour[a][1],
                                                         a == active ? 0.2 : axisColour[a][2]);
    }

    /** Gizmo, box widget and waypoint state after a selection, tool or document change. */
    void syncTools() {
        QStringList selection = document.selection();
        QString single = selection.size() == 1 ? selection.front() : QString();
        auto trigger = entries.find(single);
        bool box = trigger != entries.end() && trigger->second.trigger;
        if (box) {
            boxEntity = single;
            placeBox(trigger->second);
            if (!boxWidget->GetEnabled()) boxWidget->On();
        } else if (boxWidget->GetEnabled()) {
            boxWidget->Off();
            boxEntity.clear();
        }
        gizmoShown = false;
        if (!box && !gizmoDrag)
            for (const QString& name : selection)
                if (auto it = entries.find(name); it != entries.end()) {
                    gizmoOrigin = glm::dvec3(it->second.pose.position);
                    gizmoShown = true;
                    break;
                }
        if (gizmoDrag) gizmoShown = true;
        for (int t = 0; t < 3; ++t)
            for (int a = 0; a < 3; ++a)
                gizmo[t][a]->SetVisibility(gizmoShown && t == int(tool));
        sizeGizmo();
    }

    bool snapEnabled(Qt::KeyboardModifiers modifiers) const {
        return snap != bool(modifiers & Qt::ControlModifier);
    }

    void gizmoMove(QPointF at, Qt::KeyboardModifiers modifiers) {
        GizmoDrag& drag = *gizmoDrag;
        bool snapping = snapEnabled(modifiers);
        auto [o, d] = ray(at);
        glm::dvec3 axis = axisVector(drag.axis);
        for (auto& [name, start] : drag.start) {
            auto it = entries.find(name);
            if (it == entries.end()) continue;
            model::Pose p = start;
            if (tool == Tool::Translate) {
                auto s = lineParameter(drag.origin, axis, o, d);
                if (!s) return;
                double moved = start.position[drag.axis] + (*s - drag.startParameter);
                p.position[drag.axis] = float(snapping ? model::snapped(moved, gridStep) : moved);
            } else if (tool == Tool::Scale) {
                auto s = lineParameter(drag.origin, axis, o, d);
                if (!s) return;
                double factor = std::max(0.01, 1.0 + (*s - drag.startParameter) / gizmoSize);
                double scaled = start.scale[drag.axis] * factor;
                if (snapping) scaled = std::max(scaleStep, model::snapped(scaled, scaleStep));
                p.scale[drag.axis] = float(scaled);
            } else {
                auto hit = rayPlane(o, d, drag.origin, axis);
                if (!hit) return;
                glm::dvec3 v = *hit - drag.origin;
                if (glm::length(v) < 1e-9 || glm::length(drag.startVector) < 1e-9) return;
                double angle = std::atan2(glm::dot(glm::cross(drag.startVector, v), axis),
                                          glm::dot(drag.startVector, v));
                if (snapping) angle = glm::radians(model::snapped(glm::degrees(angle), angleStep));
                glm::quat turn = glm::angleAxis(float(angle), glm::vec3(axis));
                p.rotation = glm::normalize(turn * start.rotation);
                p.position =
                    glm::vec3(drag.origin) + turn * (start.position - glm::vec3(drag.origin));
            }
            it->second.pose = p;
            if (it->second.mesh) meshesDirty = true;
        }
        batchesDirty = true;
        if (tool == Tool::Translate && !drag.start.empty())
            if (auto it = entries.find(drag.start.front().first); it != entries.end())
                gizmoOrigin = glm::dvec3(it->second.pose.position);
        requestRender();
    }

    void gizmoRelease() {
        GizmoDrag drag = std::move(*gizmoDrag);
        gizmoDrag.reset();
        showGizmoAxis(-1);
        std::vector<std::pair<QString, model::Pose>> poses;
        for (const auto& [name, start] : drag.start)
            if (auto it = entries.find(name); it != entries.end())
                poses.emplace_back(name, it->second.pose);
        static const char* const verbs[] = {"Move", "Rotate", "Scale"};
        QString what = poses.size() == 1 ? poses.front().first
                                         : QStringLiteral("%1 entities").arg(poses.size());
        model::setPoses(document, poses, QStringLiteral("%1 %2").arg(verbs[int(tool)], what));
        // Nothing pushed (a click on a handle): show the document's values again.
        for (const auto& [name, start] : drag.start)
            update(name);
        syncTools();
        requestRender();
    }

    // --- the trigger box widget ----------------------------------------------------------

    void placeBox(const Entry& entry) {
        vtkNew<vtkTransform> t;
        t->Translate(entry.pose.position.x, entry.pose.position.y, entry.pose.position.z);
        glm::quat q = glm::normalize(entry.pose.rotation);
        float angle = glm::degrees(glm::angle(q));
        glm::vec3 axis = glm::axis(q);
        if (angle > 1e-4f) t->RotateWXYZ(angle, axis.x, axis.y, axis.z);
        t->Scale(std::max(entry.extents.x, 1e-3f), std::max(entry.extents.y, 1e-3f),
                 std::max(entry.extents.z, 1e-3f));
        boxRepresentation->SetTransform(t);
    }

    /** The box the widget shows now: centre, rotation and half-size, read from its face centres. */
    model::TriggerBox boxFromWidget() const {
        vtkNew<vtkPolyData> data;
        boxRepresentation->GetPolyData(data);
        auto point = [&](int i) {
            double* p = data->GetPoint(i);
            return glm::vec3(float(p[0]), float(p[1]), float(p[2]));
        };
        model::TriggerBox box;
        box.position = point(14);
        glm::vec3 axes[3] = {(point(9) - point(8)) * 0.5f, (point(11) - point(10)) * 0.5f,
                             (point(13) - point(12)) * 0.5f};
        glm::mat3 rotation;
        for (int i = 0; i < 3; ++i) {
            box.extents[i] = glm::length(axes[i]);
            rotation[i] = box.extents[i] > 0 ? axes[i] / box.extents[i] : glm::vec3(0);
        }
        box.rotation = glm::normalize(glm::quat_cast(rotation));
        // Plain numbers in the file: no 1.0000001 from float round trips of an untouched value.
        auto clean = [](float v) {
            return std::abs(v - std::round(v * 1e4f) / 1e4f) < 1e-5f ? std::round(v * 1e4f) / 1e4f
                                                                     : v;
        };
        for (int i = 0; i < 3; ++i) {
            box.position[i] = clean(box.position[i]);
            box.extents[i] = clean(box.extents[i]);
        }
        for (int i = 0; i < 4; ++i)
            box.rotation[i] = clean(box.rotation[i]);
        return box;
    }

    void boxMoved() {
        auto it = entries.find(boxEntity);
        if (it == entries.end()) return;
        model::TriggerBox box = boxFromWidget();
        it->second.pose.position = box.position;
        it->second.pose.rotation = box.rotation;
        it->second.extents = box.extents;
        batchesDirty = true;
        syncBatches();
    }

    void boxReleased() {
        if (boxEntity.isEmpty()) return;
        QString name = boxEntity;
        model::TriggerBox box = boxFromWidget();
        auto current = model::triggerBox(document, name);
        // Keep the document's exact values for what the drag did not change.
        if (current) {
            if (glm::length(box.position - current->position) < 1e-4f)
                box.position = current->position;
            if (std::abs(glm::dot(box.rotation, glm::normalize(current->rotation))) > 1 - 1e-6f)
                box.rotation = current->rotation;
            for (int i = 0; i < 3; ++i)
                if (std::abs(box.extents[i] - current->extents[i]) < 1e-4f)
                    box.extents[i] = current->extents[i];
        }
        model::setTriggerBox(document, name, box);
        update(name);
        syncTools();
        requestRender();
    }

    // --- waypoints ----------------------------------------------------------------------

    /** The single selected entity when it is a patrol route. */
    Entry* selectedRoute(QString* name = nullptr) {
        if (document.selection().size() != 1) return nullptr;
        auto it = entries.find(document.selection().front());
        if (it == entries.end() || it->second.routeComponent.isEmpty()) return nullptr;
        if (name) *name = it->first;
        return &it->second;
    }

    int waypointHit(QPointF at) {
        QString name;
        Entry* route = selectedRoute(&name);
        if (!route) return -1;
        int best = -1;
        double bestDistance = 10.0;
        for (std::size_t i = 0; i < route->waypoints.size(); ++i)
            if (auto p = project(route->waypoints[i].position + glm::vec3(0, 0.15f, 0)))
                if (double distance = std::hypot(p->x() - at.x(), p->y() - at.y());
                    distance < bestDistance) {
                    bestDistance = distance;
                    best = int(i);
                }
        return best;
    }

    void selectWaypoint(const QString& route, int index) {
        waypointRoute = route;
        selectedWaypoint = index;
        batchesDirty = true;
        requestRender();
    }

    /** Ctrl+click with a route selected: insert on the segment under the cursor, else append. */
    void addWaypoint(QPointF at) {
        QString name;
        Entry* route = selectedRoute(&name);
        if (!route) return;
        std::vector<ai::Waypoint> list = route->waypoints;
        int insertAt = int(list.size());
        std::size_t segments =
            list.size() < 2 ? 0
                            : list.size() - 1 +
                                  (route->routeType == ai::RouteType::Circular && list.size() > 2);
        double bestDistance = 8.0;
        for (std::size_t i = 0; i < segments; ++i) {
            auto a = project(list[i].position + glm::vec3(0, 0.15f, 0));
            auto b = project(list[(i + 1) % list.size()].position + glm::vec3(0, 0.15f, 0));
            if (a && b)
                if (double distance = segmentDistance(at, *a, *b); distance < bestDistance) {
                    bestDistance = distance;
                    insertAt = int(i) + 1;
                }
        }
        ai::Waypoint waypoint;
        glm::dvec3 p = surfaceAt(at);
        if (insertAt <
            int(list.size())) { // on the segment: between its ends' heights, at the cursor
            auto [o, d] = ray(at);
            const ai::Waypoint& from = list[std::size_t(insertAt - 1)];
            if (auto hit = rayPlane(o, d, glm::dvec3(from.position), glm::dvec3(0, 1, 0))) p = *hit;
        }
        if (snap) {
            p.x = model::snapped(p.x, gridStep);
            p.z = model::snapped(p.z, gridStep);
        }
        waypoint.position = glm::vec3(p);
        bool appended = insertAt == int(list.size());
        list.insert(list.begin() + insertAt, waypoint);
        model::setWaypoints(document, name, route->routeComponent, list,
                            appended ? QStringLiteral("Add waypoint to %1").arg(name)
                                     : QStringLiteral("Insert waypoint in %1").arg(name));
        selectWaypoint(name, insertAt);
    }

    int dragCount = 0;
    void waypointMove(QPointF at, Qt::KeyboardModifiers modifiers) {
        QString name;
        Entry* route = selectedRoute(&name);
        WaypointDrag& drag = *waypointDrag;
        if (!route || drag.index >= int(drag.start.size())) return;
        auto [o, d] = ray(at);
        glm::vec3 height = drag.start[std::size_t(drag.index)].position;
        auto hit = rayPlane(o, d, glm::dvec3(height), glm::dvec3(0, 1, 0));
        if (!hit) return;
        if (snapEnabled(modifiers)) {
            hit->x = model::snapped(hit->x, gridStep);
            hit->z = model::snapped(hit->z, gridStep);
        }
        std::vector<ai::Waypoint> list = route->waypoints;
        if (drag.index >= int(list.size())) return;
        list[std::size_t(drag.index)].position = glm::vec3(float(hit->x), height.y, float(hit->z));
        drag.moved = true;
        // Live edits merged into one undo step per drag.
        model::setWaypoints(document, name, route->routeComponent, list,
                            QStringLiteral("Move waypoint of %1").arg(name),
                            QStringLiteral("waypoint-drag-%1").arg(dragCount));
    }

    /** True when a waypoint of the selected route is picked: Del is then the waypoint's. */
    bool waypointPicked() {
        QString name;
        Entry* route = selectedRoute(&name);
        return route && name == waypointRoute && selectedWaypoint >= 0 &&
               selectedWaypoint < int(route->waypoints.size());
    }

    /**
     * The picked route changed (an undo, the inspector, or the tools' own edit): the pick stays
     * only while the route has as many waypoints as before (the same ones, moved perhaps). Else
     * it is dropped, so Del never deletes a waypoint nobody picked, nor is swallowed by a pick
     * that no longer exists; the tools' own adds and deletes pick again after their edit.
     */
    void pickedRouteChanged(std::size_t waypointsBefore) {
        auto it = entries.find(waypointRoute);
        if (it == entries.end() || it->second.waypoints.size() != waypointsBefore ||
            selectedWaypoint >= int(it->second.waypoints.size()))
            selectWaypoint(it == entries.end() ? QString() : waypointRoute, -1);
    }

    void deleteWaypoint() {
        QString name;
        Entry* route = selectedRoute(&name);
        if (!route || !waypointPicked()) return;
        std::vector<ai::Waypoint> list = route->waypoints;
        list.erase(list.begin() + selectedWaypoint);
        model::setWaypoints(document, name, route->routeComponent, list,
                            QStringLiteral("Delete waypoint of %1").arg(name));
        selectWaypoint(name, list.empty() ? -1 : std::min(selectedWaypoint, int(list.size()) - 1));
    }

    // --- fly mode -----------------------------------------------------------------------

    void flyStep() {
        double dt = std::min(0.1, flyClock.restart() / 1000.0);
        if (!flying || flyKeys.empty()) return;
        vtkCamera* camera = renderer->GetActiveCamera();
        glm::dvec3 eye = toD(camera->GetPosition()), focal = toD(camera->GetFocalPoint());
        glm::dvec3 forward = glm::normalize(focal - eye), up(0, 1, 0);
        glm::dvec3 right = glm::cross(forward, up);
        if (glm::length(right) < 1e-6) right = glm::dvec3(1, 0, 0);
        right = glm::normalize(right);
        glm::dvec3 move(0.0);
        if (flyKeys.count(Qt::Key_W)) move += forward;
        if (flyKeys.count(Qt::Key_S)) move -= forward;
        if (flyKeys.count(Qt::Key_D)) move += right;
        if (flyKeys.count(Qt::Key_A)) move -= right;
        if (flyKeys.count(Qt::Key_E)) move += up;
        if (flyKeys.count(Qt::Key_Q)) move -= up;
        move *= speed * dt;
        camera->SetPosition(eye.x + move.x, eye.y + move.y, eye.z + move.z);
        camera->SetFocalPoint(focal.x + move.x, focal.y + move.y, focal.z + move.z);
        renderer->ResetCameraClippingRange();
        requestRender();
    }

    void flyLook(QPoint at) {
        QPoint delta = at - flyLast;
        flyLast = at;
        vtkCamera* camera = renderer->GetActiveCamera();
        camera->Yaw(-delta.x() * 0.25);
        glm::dvec3 eye = toD(camera->GetPosition()), focal = toD(camera->GetFocalPoint());
        double pitch =
            glm::degrees(std::asin(std::clamp(glm::normalize(focal - eye).y, -1.0, 1.0)));
        double turn = std::clamp(-delta.y() * 0.25, -85.0 - pitch, 85.0 - pitch);
        camera->Pitch(turn);
        camera->SetViewUp(0, 1, 0);
        camera->OrthogonalizeViewUp();
        renderer->ResetCameraClippingRange();
        requestRender();
    }

    // --- rendering ----------------------------------------------------------------------

    void requestRender() {
        if (renderPending) return;
        renderPending = true;
        QTimer::singleShot(0, &self, [this] { renderNow(); });
    }

    void renderNow() {
        renderPending = false;
        syncMeshes();
        syncBatches();
        renderer->ResetCameraClippingRange();
        if (widget->isVisible())
            window->Render();
        else
            widget->update();
    }

    void placeCamera() {
        renderer->ResetCamera();
        vtkCamera* camera = renderer->GetActiveCamera();
        double* focal = camera->GetFocalPoint();
        double distance = camera->GetDistance();
        // A three-quarter view from the south, looking down on the level.
        camera->SetPosition(focal[0] + 0.35 * distance, focal[1] + 0.55 * distance,
                            focal[2] + 0.75 * distance);
        camera->SetViewUp(0, 1, 0);
        renderer->ResetCamera();
        camera->Dolly(1.6);
        renderer->ResetCameraClippingRange();
    }

    void setLegend() {
        for (auto& text : legend)
            text->SetVisibility(bool(lodDistance));
        if (!lodDistance) return;
        legend[0]->SetInput(QStringLiteral("LOD at %1 m").arg(*lodDistance).toUtf8().constData());
        static const char* const levels[] = {"0  full mesh", "1", "2", "3"};
        for (int i = 0; i < 4; ++i)
            legend[std::size_t(i) + 1]->SetInput(levels[i]);
    }
};

SceneViewport::SceneViewport(model::Document& document, QWidget* parent)
    : QWidget(parent), m_impl(std::make_unique<Impl>(*this, document)) {
    Impl& d = *m_impl;
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    d.widget = new QVTKOpenGLNativeWidget(this);
    d.widget->setObjectName("vtkView");
    d.widget->setFocusPolicy(Qt::StrongFocus);
    d.widget->installEventFilter(this);
    layout->addWidget(d.widget);
    setAcceptDrops(true);
    d.rubberBand = new QRubberBand(QRubberBand::Rectangle, d.widget);

    d.window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    d.widget->setRenderWindow(d.window);
    d.window->SetNumberOfLayers(2);
    d.renderer = vtkSmartPointer<vtkRenderer>::New();
    d.renderer->GradientBackgroundOn();
    d.renderer->SetBackground(0.09, 0.10, 0.13);
    d.renderer->SetBackground2(0.22, 0.25, 0.32);
    d.window->AddRenderer(d.renderer);
    // The gizmo is drawn over the scene, seen from the scene's camera (copied as each frame
    // starts).
    d.gizmoRenderer = vtkSmartPointer<vtkRenderer>::New();
    d.gizmoRenderer->SetLayer(1);
    d.gizmoRenderer->InteractiveOff();
    d.window->AddRenderer(d.gizmoRenderer);
    d.makeGizmo();

    vtkNew<CameraStyle> style;
    style->SetDefaultRenderer(d.renderer);
    d.window->GetInteractor()->SetInteractorStyle(style);

    // Icon shapes, about half a metre, and the waypoint handle.
    {
        vtkNew<vtkSphereSource> marker;
        marker->SetRadius(0.25);
        marker->Update();
        vtkNew<vtkSphereSource> light; // a diamond
        light->SetRadius(0.3);
        light->SetThetaResolution(4);
        light->SetPhiResolution(3);
        light->Update();
        vtkNew<vtkConeSource> sound; // a loudspeaker's cone, opening the way it faces
        sound->SetHeight(0.45);
        sound->SetRadius(0.22);
        sound->SetDirection(-1, 0, 0);
        sound->SetResolution(12);
        sound->Update();
        vtkNew<vtkConeSource> camera; // a viewing pyramid, apex at the eye
        camera->SetHeight(0.5);
        camera->SetRadius(0.3);
        camera->SetDirection(-1, 0, 0);
        camera->SetResolution(4);
        camera->Update();
        vtkNew<vtkArrowSource> start; // an arrow the way the player will face
        start->SetTipRadius(0.15);
        start->SetShaftRadius(0.06);
        start->Update();
        vtkNew<vtkTransform> arrowPlace;
        arrowPlace->Translate(-0.4, 0, 0);
        arrowPlace->Scale(0.8, 0.8, 0.8);
        vtkNew<vtkTransformPolyDataFilter> arrow;
        arrow->SetTransform(arrowPlace);
        arrow->SetInputData(start->GetOutput());
        arrow->Update();
        d.iconSources = {marker->GetOutput(), light->GetOutput(), sound->GetOutput(),
                         camera->GetOutput(), arrow->GetOutput()};
        vtkNew<vtkSphereSource> handle;
        handle->SetRadius(0.18);
        handle->Update();
        d.handleSource = handle->GetOutput();
    }
    for (int k = 0; k < kIconKinds; ++k) {
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDirectScalars();
        d.iconActors[std::size_t(k)] = vtkSmartPointer<vtkActor>::New();
        d.iconActors[std::size_t(k)]->SetMapper(mapper);
        d.iconActors[std::size_t(k)]->PickableOff();
        d.renderer->AddActor(d.iconActors[std::size_t(k)]);
    }
    d.triggerFaces = batchActor(d.renderer);
    d.triggerFaces->GetProperty()->SetOpacity(0.22);
    d.triggerFaces->GetProperty()->BackfaceCullingOff();
    d.triggerEdges = vtkSmartPointer<vtkActor>::New();
    d.triggerEdges->SetMapper(d.triggerFaces->GetMapper());
    d.triggerEdges->GetProperty()->SetRepresentationToWireframe();
    d.triggerEdges->GetProperty()->LightingOff();
    d.triggerEdges->PickableOff();
    d.renderer->AddActor(d.triggerEdges);
    d.routeLines = batchActor(d.renderer);
    d.routeLines->GetProperty()->SetLineWidth(2);
    {
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetScalarModeToUsePointData();
        mapper->SetColorModeToDirectScalars();
        d.waypointHandles = vtkSmartPointer<vtkActor>::New();
        d.waypointHandles->SetMapper(mapper);
        d.waypointHandles->PickableOff();
        d.renderer->AddActor(d.waypointHandles);
    }
    d.perceptionFill = batchActor(d.renderer);
    d.perceptionFill->GetProperty()->SetOpacity(0.16);
    d.perceptionLines = batchActor(d.renderer);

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

    // The LOD legend, bottom left.
    for (std::size_t i = 0; i < d.legend.size(); ++i) {
        d.legend[i] = vtkSmartPointer<vtkTextActor>::New();
        vtkTextProperty* p = d.legend[i]->GetTextProperty();
        p->SetFontSize(14);
        p->SetBold(i == 0);
        if (i == 0)
            p->SetColor(0.95, 0.95, 0.95);
        else
            p->SetColor(const_cast<double*>(kLodColours[i - 1]));
        d.legend[i]->SetDisplayPosition(10, 10 + int(d.legend.size() - 1 - i) * 18);
        d.legend[i]->VisibilityOff();
        d.renderer->AddActor2D(d.legend[i]);
    }

    // The box widget for the selected trigger volume.
    d.boxRepresentation = vtkSmartPointer<vtkBoxRepresentation>::New();
    d.boxRepresentation->SetPlaceFactor(1.0);
    double unit[6] = {-1, 1, -1, 1, -1, 1};
    d.boxRepresentation->PlaceWidget(unit);
    d.boxRepresentation->GetOutlineProperty()->SetColor(1.0, 0.6, 0.1);
    d.boxWidget = vtkSmartPointer<vtkBoxWidget2>::New();
    d.boxWidget->SetInteractor(d.window->GetInteractor());
    d.boxWidget->SetRepresentation(d.boxRepresentation);
    d.boxWidget->SetCurrentRenderer(d.renderer);
    d.boxWidget->SetScalingEnabled(false); // right drag is fly mode; faces resize
    {
        vtkNew<vtkCallbackCommand> moved;
        moved->SetClientData(&d);
        moved->SetCallback([](vtkObject*, unsigned long, void* impl, void*) {
            static_cast<Impl*>(impl)->boxMoved();
        });
        d.boxWidget->AddObserver(vtkCommand::InteractionEvent, moved);
        vtkNew<vtkCallbackCommand> released;
        released->SetClientData(&d);
        released->SetCallback([](vtkObject*, unsigned long, void* impl, void*) {
            // After VTK has finished with the event: the edit re-places the widget.
            auto* self = static_cast<Impl*>(impl);
            QTimer::singleShot(0, &self->self, [self] { self->boxReleased(); });
        });
        d.boxWidget->AddObserver(vtkCommand::EndInteractionEvent, released);
    }

    vtkNew<vtkCallbackCommand> starting;
    starting->SetClientData(&d);
    starting->SetCallback([](vtkObject*, unsigned long, void* impl, void*) {
        auto* self = static_cast<Impl*>(impl);
        self->syncMeshes();
        self->syncBatches();
        self->sizeGizmo();
    });
    d.renderer->AddObserver(vtkCommand::StartEvent, starting);
    vtkNew<vtkCallbackCommand> rendered;
    rendered->SetClientData(this);
    rendered->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* viewport = static_cast<SceneViewport*>(self);
        viewport->m_impl->rendered = true;
        Q_EMIT viewport->frameRendered();
    });
    d.window->AddObserver(vtkCommand::EndEvent, rendered);

    // Actions: the tools, snapping, overlays, LOD preview.
    d.toolGroup = new QActionGroup(this);
    auto makeTool = [&](const QString& text, const QString& key, Tool tool, const char* name) {
        auto* action = new QAction(text, this);
        action->setObjectName(name);
        action->setShortcut(QKeySequence(key));
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        action->setCheckable(true);
        action->setToolTip(QStringLiteral("%1 (%2)").arg(text, key));
        d.toolGroup->addAction(action);
        addAction(action);
        connect(action, &QAction::triggered, this, [this, tool] { setTool(tool); });
        return action;
    };
    d.translateAction = makeTool(tr("Translate"), "W", Tool::Translate, "translateTool");
    d.rotateAction = makeTool(tr("Rotate"), "E", Tool::Rotate, "rotateTool");
    d.scaleAction = makeTool(tr("Scale"), "R", Tool::Scale, "scaleTool");
    d.translateAction->setChecked(true);
    d.snapAction = new QAction(tr("Snap"), this);
    d.snapAction->setObjectName("snapToggle");
    d.snapAction->setCheckable(true);
    d.snapAction->setToolTip(
        tr("Snap to the grid, angle and scale steps (Ctrl while dragging inverts)"));
    connect(d.snapAction, &QAction::toggled, this, [this](bool on) { m_impl->snap = on; });
    addAction(d.snapAction);
    d.overlayAction = new QAction(tr("Guard perception"), this);
    d.overlayAction->setObjectName("perceptionToggle");
    d.overlayAction->setCheckable(true);
    d.overlayAction->setChecked(true);
    d.overlayAction->setToolTip(tr("Show guards' sight cones and hearing radii"));
    connect(d.overlayAction, &QAction::toggled, this,
            [this](bool on) { setPerceptionOverlays(on); });
    addAction(d.overlayAction);
    d.lodAction = new QAction(tr("LOD preview"), this);
    d.lodAction->setObjectName("lodPreviewToggle");
    d.lodAction->setCheckable(true);
    d.lodAction->setToolTip(tr(
        "Colour meshes by the LOD level they use at the camera's distance from what it looks at"));
    connect(d.lodAction, &QAction::toggled, this, [this](bool on) {
        setLodPreview(on ? std::optional<double>(m_impl->renderer->GetActiveCamera()->GetDistance())
                         : std::nullopt);
    });
    addAction(d.lodAction);

    d.flyTimer.setInterval(16);
    connect(&d.flyTimer, &QTimer::timeout, this, [this] { m_impl->flyStep(); });

    connect(&document, &model::Document::opened, this, [this] {
        m_impl->rebuild();
        m_impl->openedRebuilt = true; // the entitiesChanged that follows needs no second rebuild
        m_impl->placeCamera();
        m_impl->syncTools();
        m_impl->requestRender();
    });
    connect(&document, &model::Document::entitiesChanged, this, [this] {
        if (!std::exchange(m_impl->openedRebuilt, false)) m_impl->rebuild();
        m_impl->selectionChanged();
        m_impl->requestRender();
    });
    connect(&document, &model::Document::entityChanged, this, [this](const QString& name) {
        Impl& d = *m_impl;
        auto before = d.entries.find(name);
        std::size_t waypointsBefore =
            before != d.entries.end() ? before->second.waypoints.size() : 0;
        d.update(name);
        if (name == d.waypointRoute) d.pickedRouteChanged(waypointsBefore);
        if (!d.gizmoDrag) d.syncTools();
        d.requestRender();
    });
    connect(&document, &model::Document::selectionChanged, this, [this] {
        m_impl->selectionChanged();
        m_impl->requestRender();
    });
    if (document.isOpen()) {
        d.rebuild();
        d.placeCamera();
        d.syncTools();
    }
}

SceneViewport::~SceneViewport() {
    m_impl->boxWidget->Off();
    m_impl->flyTimer.stop();
}

void SceneViewport::setDefaultSurfaceFormat() {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

QWidget* SceneViewport::renderWidget() const {
    return m_impl->widget;
}

QImage SceneViewport::grabFrame() {
    m_impl->renderNow(); // what the document and camera are now, not the last frame
    return m_impl->widget->grabFramebuffer();
}

bool SceneViewport::hasRendered() const {
    return m_impl->rendered;
}

QList<QAction*> SceneViewport::toolActions() const {
    const Impl& d = *m_impl;
    return {d.translateAction, d.rotateAction,  d.scaleAction,
            d.snapAction,      d.overlayAction, d.lodAction};
}

SceneViewport::Tool SceneViewport::tool() const {
    return m_impl->tool;
}

void SceneViewport::setTool(Tool tool) {
    Impl& d = *m_impl;
    if (d.gizmoDrag) return;
    bool changed = d.tool != tool;
    d.tool = tool;
    (tool == Tool::Translate ? d.translateAction
     : tool == Tool::Rotate  ? d.rotateAction
                             : d.scaleAction)
        ->setChecked(true);
    d.syncTools();
    d.requestRender();
    if (changed) Q_EMIT toolChanged(tool);
}

bool SceneViewport::snapping() const {
    return m_impl->snap;
}
void SceneViewport::setSnapping(bool on) {
    m_impl->snapAction->setChecked(on);
}
double SceneViewport::gridStep() const {
    return m_impl->gridStep;
}
void SceneViewport::setGridStep(double metres) {
    m_impl->gridStep = std::max(0.0, metres);
}
double SceneViewport::angleStep() const {
    return m_impl->angleStep;
}
void SceneViewport::setAngleStep(double degrees) {
    m_impl->angleStep = std::max(0.0, degrees);
}
double SceneViewport::scaleStep() const {
    return m_impl->scaleStep;
}
void SceneViewport::setScaleStep(double step) {
    m_impl->scaleStep = std::max(0.0, step);
}

bool SceneViewport::perceptionOverlays() const {
    return m_impl->overlays;
}

void SceneViewport::setPerceptionOverlays(bool visible) {
    Impl& d = *m_impl;
    if (d.overlayAction->isChecked() != visible)
        d.overlayAction->setChecked(visible); // comes back here
    if (d.overlays == visible) return;
    d.overlays = visible;
    d.batchesDirty = true;
    d.requestRender();
}

void SceneViewport::setLodPreview(std::optional<double> distance) {
    Impl& d = *m_impl;
    d.lodDistance = distance;
    {
        QSignalBlocker block(d.lodAction);
        d.lodAction->setChecked(bool(distance));
    }
    d.meshesDirty = true;
    d.setLegend();
    d.requestRender();
}

std::optional<double> SceneViewport::lodPreview() const {
    return m_impl->lodDistance;
}

int SceneViewport::previewLodLevel(const QString& entity) const {
    auto it = m_impl->entries.find(entity);
    return it == m_impl->entries.end() || !m_impl->lodDistance ? -1 : m_impl->lodLevel(it->second);
}

std::optional<QVector3D> SceneViewport::entityCentre(const QString& entity) const {
    auto c = m_impl->centre(entity);
    if (!c) return std::nullopt;
    return QVector3D(c->x, c->y, c->z);
}

std::optional<QPoint> SceneViewport::worldToScreen(const QVector3D& point) const {
    auto p = m_impl->project(glm::dvec3(point.x(), point.y(), point.z()));
    if (!p) return std::nullopt;
    return p->toPoint();
}

std::optional<QPoint> SceneViewport::entityScreenPosition(const QString& entity) const {
    auto c = m_impl->centre(entity);
    if (!c) return std::nullopt;
    auto p = m_impl->project(glm::dvec3(*c));
    if (!p) return std::nullopt;
    return p->toPoint();
}

QString SceneViewport::entityAt(QPoint position) const {
    return m_impl->pick(position);
}

int SceneViewport::meshActorCount() const {
    int count = 0;
    for (const auto& [name, entry] : m_impl->entries)
        count += entry.mesh ? 1 : 0;
    return count;
}

int SceneViewport::loadedMeshCount() const {
    int count = 0;
    for (const auto& [file, mesh] : m_impl->meshes)
        count += mesh.data ? 1 : 0;
    return count;
}

int SceneViewport::propCount() const {
    return m_impl->renderer->GetViewProps()->GetNumberOfItems();
}

bool SceneViewport::isHighlighted(const QString& entity) const {
    auto it = m_impl->entries.find(entity);
    return it != m_impl->entries.end() && it->second.selected;
}

QString SceneViewport::iconKind(const QString& entity) const {
    auto it = m_impl->entries.find(entity);
    if (it == m_impl->entries.end() || it->second.kind == Kind::Mesh || it->second.trigger)
        return {};
    return QString::fromLatin1(kKindNames[int(it->second.kind)]);
}

std::optional<QPoint> SceneViewport::gizmoHandlePosition(Axis axis) const {
    const Impl& d = *m_impl;
    if (!d.gizmoShown) return std::nullopt;
    const_cast<Impl&>(d).sizeGizmo();
    int a = int(axis);
    glm::dvec3 at = d.gizmoOrigin + Impl::axisVector(a) * d.gizmoSize * 0.9;
    if (d.tool == Tool::Rotate) // a point on the ring
        at = d.gizmoOrigin + Impl::axisVector((a + 1) % 3) * d.gizmoSize;
    auto p = d.project(at);
    if (!p) return std::nullopt;
    return p->toPoint();
}

std::optional<QPoint> SceneViewport::triggerHandlePosition(int face) const {
    const Impl& d = *m_impl;
    if (!d.boxWidget->GetEnabled() || face < 0 || face > 5) return std::nullopt;
    vtkNew<vtkPolyData> data;
    d.boxRepresentation->GetPolyData(data);
    auto p = d.project(toD(data->GetPoint(8 + face)));
    if (!p) return std::nullopt;
    return p->toPoint();
}

bool SceneViewport::boxWidgetShown() const {
    return m_impl->boxWidget->GetEnabled();
}

std::optional<QPoint> SceneViewport::waypointPosition(const QString& route, int index) const {
    auto it = m_impl->entries.find(route);
    if (it == m_impl->entries.end() || index < 0 || index >= int(it->second.waypoints.size()))
        return std::nullopt;
    auto p = m_impl->project(
        glm::dvec3(it->second.waypoints[std::size_t(index)].position + glm::vec3(0, 0.15f, 0)));
    if (!p) return std::nullopt;
    return p->toPoint();
}

int SceneViewport::selectedWaypoint() const {
    return m_impl->selectedWaypoint;
}

bool SceneViewport::isFlying() const {
    return m_impl->flying;
}
double SceneViewport::flySpeed() const {
    return m_impl->speed;
}

QVector3D SceneViewport::cameraFocalPoint() const {
    double* f = m_impl->renderer->GetActiveCamera()->GetFocalPoint();
    return QVector3D(float(f[0]), float(f[1]), float(f[2]));
}

QVector3D SceneViewport::cameraPosition() const {
    double* p = m_impl->renderer->GetActiveCamera()->GetPosition();
    return QVector3D(float(p[0]), float(p[1]), float(p[2]));
}

void SceneViewport::setCamera(const QVector3D& position, const QVector3D& focalPoint,
                              const QVector3D& viewUp) {
    vtkCamera* camera = m_impl->renderer->GetActiveCamera();
    camera->SetPosition(position.x(), position.y(), position.z());
    camera->SetFocalPoint(focalPoint.x(), focalPoint.y(), focalPoint.z());
    camera->SetViewUp(viewUp.x(), viewUp.y(), viewUp.z());
    camera->SetViewAngle(30);
    m_impl->renderer->ResetCameraClippingRange();
    m_impl->requestRender();
}

void SceneViewport::focusSelection() {
    Impl& d = *m_impl;
    double bounds[6] = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
    bool any = false;
    for (const QString& name : d.document.selection()) {
        auto it = d.entries.find(name);
        if (it == d.entries.end()) continue;
        double b[6];
        if (it->second.mesh) {
            auto w = d.worldBounds(it->second);
            std::copy(w.begin(), w.end(), b);
        } else {
            glm::vec3 c = *d.centre(name);
            glm::vec3 r = it->second.trigger ? it->second.extents : glm::vec3(0.5f);
            double half = std::max({r.x, r.y, r.z});
            for (int i = 0; i < 3; ++i) {
                b[2 * i] = c[i] - half;
                b[2 * i + 1] = c[i] + half;
            }
        }
        for (int i = 0; i < 6; i += 2) {
            bounds[i] = std::min(bounds[i], b[i]);
            bounds[i + 1] = std::max(bounds[i + 1], b[i + 1]);
        }
        any = true;
    }
    if (!any) return;
    d.renderer->ResetCamera(bounds); // keeps the view direction
    d.renderer->ResetCameraClippingRange();
    d.requestRender();
}

void SceneViewport::renderNow() {
    m_impl->renderNow();
}

void SceneViewport::resetCamera() {
    m_impl->placeCamera();
    m_impl->requestRender();
}

bool SceneViewport::eventFilter(QObject* watched, QEvent* event) {
    Impl& d = *m_impl;
    if (watched != d.widget || !d.document.isOpen()) return QWidget::eventFilter(watched, event);
    auto flyKey = [](int key) {
        return key == Qt::Key_W || key == Qt::Key_A || key == Qt::Key_S || key == Qt::Key_D ||
               key == Qt::Key_Q || key == Qt::Key_E;
    };
    auto* mouse = dynamic_cast<QMouseEvent*>(event);
    switch (event->type()) {
    case QEvent::ShortcutOverride: {
        auto* key = static_cast<QKeyEvent*>(event);
        // While flying the movement keys are not the tool shortcuts; Del on a picked waypoint is
        // the waypoint's.
        if ((d.flying && flyKey(key->key())) ||
            (key->key() == Qt::Key_Delete && d.waypointPicked())) {
            event->accept();
            return true;
        }
        return false;
    }
    case QEvent::KeyPress: {
        auto* key = static_cast<QKeyEvent*>(event);
        if (d.flying && flyKey(key->key())) {
            d.flyKeys.insert(key->key());
            return true;
        }
        if (key->key() == Qt::Key_Delete && d.waypointPicked()) {
            d.deleteWaypoint();
            return true;
        }
        return true; // VTK's own keys (w wireframe, e exit, ...) stay off
    }
    case QEvent::KeyRelease: {
        auto* key = static_cast<QKeyEvent*>(event);
        if (!key->isAutoRepeat()) d.flyKeys.erase(key->key());
        return true;
    }
    case QEvent::Wheel:
        if (d.flying) {
            auto* wheel = static_cast<QWheelEvent*>(event);
            d.speed =
                std::clamp(d.speed * std::pow(1.25, wheel->angleDelta().y() / 120.0), 0.25, 500.0);
            return true;
        }
        return false;
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick: {
        d.widget->setFocus(Qt::MouseFocusReason);
        QPointF at = mouse->localPos();
        if (mouse->button() == Qt::RightButton && !(mouse->modifiers() & Qt::AltModifier)) {
            d.flying = true;
            d.flyLast = mouse->pos();
            d.flyKeys.clear();
            d.flyClock.start();
            d.flyTimer.start();
            return true;
        }
        if (mouse->button() != Qt::LeftButton || (mouse->modifiers() & Qt::AltModifier))
            return false;
        QString route;
        if (d.selectedRoute(&route)) {
            if (int index = d.waypointHit(at); index >= 0) {
                d.selectWaypoint(route, index);
                ++d.dragCount;
                d.waypointDrag = Impl::WaypointDrag{index, d.selectedRoute()->waypoints, false};
                return true;
            }
            if (mouse->modifiers() & Qt::ControlModifier) {
                d.addWaypoint(at);
                return true;
            }
        }
        if (d.boxWidget->GetEnabled()) {
            int* size = d.window->GetSize();
            int x = int(at.x() * d.ratio()), y = int(size[1] - 1 - at.y() * d.ratio());
            if (d.boxRepresentation->ComputeInteractionState(x, y) != vtkBoxRepresentation::Outside)
                return false;
        }
        if (int axis = d.gizmoHit(at); axis >= 0) {
            Impl::GizmoDrag drag;
            drag.axis = axis;
            drag.origin = d.gizmoOrigin;
            auto [o, dir] = d.ray(at);
            glm::dvec3 a = Impl::axisVector(axis);
            drag.startParameter = lineParameter(drag.origin, a, o, dir).value_or(0.0);
            if (auto hit = rayPlane(o, dir, drag.origin, a)) drag.startVector = *hit - drag.origin;
            for (const QString& name : d.document.selection())
                if (auto it = d.entries.find(name); it != d.entries.end())
                    drag.start.emplace_back(name, it->second.pose);
            d.gizmoDrag = std::move(drag);
            d.showGizmoAxis(axis);
            d.requestRender();
            return true;
        }
        d.pressAt = mouse->pos();
        return true;
    }
    case QEvent::MouseMove: {
        if (d.flying) {
            d.flyLook(mouse->pos());
            return true;
        }
        if (d.gizmoDrag) {
            d.gizmoMove(mouse->localPos(), mouse->modifiers());
            return true;
        }
        if (d.waypointDrag) {
            d.waypointMove(mouse->localPos(), mouse->modifiers());
            return true;
        }
        if (d.pressAt && (mouse->buttons() & Qt::LeftButton)) {
            if ((mouse->pos() - *d.pressAt).manhattanLength() > 4) {
                d.rubberBand->setGeometry(QRect(*d.pressAt, mouse->pos()).normalized());
                d.rubberBand->show();
            }
            return true;
        }
        return false;
    }
    case QEvent::MouseButtonRelease: {
        if (mouse->button() == Qt::RightButton && d.flying) {
            d.flying = false;
            d.flyKeys.clear();
            d.flyTimer.stop();
            return true;
        }
        if (mouse->button() != Qt::LeftButton) return false;
        if (d.gizmoDrag) {
            d.gizmoMove(mouse->localPos(), mouse->modifiers());
            d.gizmoRelease();
            return true;
        }
        if (d.waypointDrag) {
            d.waypointDrag.reset();
            return true;
        }
        if (!d.pressAt) return false;
        QPoint press = *d.pressAt;
        d.pressAt.reset();
        bool add = mouse->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier);
        QStringList selection = add ? d.document.selection() : QStringList();
        if (d.rubberBand->isVisible()) { // box selection: every entity whose centre is inside
            d.rubberBand->hide();
            QRectF box = QRectF(QRect(press, mouse->pos()).normalized());
            for (const std::string& name : d.document.scene().entityNames()) {
                QString n = qs(name);
                auto it = d.entries.find(n);
                if (it == d.entries.end() || !it->second.visible) continue;
                if (auto c = d.centre(n))
                    if (auto p = d.project(glm::dvec3(*c));
                        p && box.contains(*p) && !selection.contains(n))
                        selection << n;
            }
        } else {
            QString name = d.pick(mouse->localPos());
            if (!name.isEmpty()) {
                if (add && selection.contains(name))
                    selection.removeAll(name);
                else
                    selection << name;
            }
            // A click on a route's waypoint picks that waypoint too.
            if (auto it = d.entries.find(name);
                !add && it != d.entries.end() && !it->second.waypoints.empty()) {
                d.document.setSelection(selection);
                if (int index = d.waypointHit(mouse->localPos()); index >= 0)
                    d.selectWaypoint(name, index);
                return true;
            }
        }
        d.document.setSelection(selection);
        return true;
    }
    default:
        return false;
    }
}

void SceneViewport::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasFormat(QString::fromLatin1(kTemplateMimeType)))
        event->acceptProposedAction();
}

void SceneViewport::dragMoveEvent(QDragMoveEvent* event) {
    if (event->mimeData()->hasFormat(QString::fromLatin1(kTemplateMimeType)))
        event->acceptProposedAction();
}

void SceneViewport::dropEvent(QDropEvent* event) {
    Impl& d = *m_impl;
    if (!d.document.isOpen() ||
        !event->mimeData()->hasFormat(QString::fromLatin1(kTemplateMimeType)))
        return;
    QString templateName =
        QString::fromUtf8(event->mimeData()->data(QString::fromLatin1(kTemplateMimeType)))
            .trimmed();
    QPointF at = d.widget->mapFrom(this, event->pos());
    glm::dvec3 p = d.surfaceAt(at);
    if (d.snap) {
        p.x = model::snapped(p.x, d.gridStep);
        p.z = model::snapped(p.z, d.gridStep);
    }
    auto clean = [](double v) {
        return std::abs(v) < 1e-6 ? 0.0 : std::round(v * 1000.0) / 1000.0;
    }; // mm
    QString error;
    QString name = model::placeTemplate(
        d.document, templateName,
        glm::vec3(float(clean(p.x)), float(clean(p.y)), float(clean(p.z))), &error);
    if (name.isEmpty()) {
        core::log(core::LogLevel::Warning, "studio",
                  "cannot place `" + ss(templateName) + "`: " + ss(error));
        event->ignore();
        return;
    }
    event->acceptProposedAction();
}

} // namespace kage::studio::viewport
