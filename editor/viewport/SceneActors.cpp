#include "editor/viewport/SceneActors.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"
#include "editor/viewport/ViewportCamera.h"
#include "editor/viewport/ViewportColours.h"

#include "runtime/core/Log.h"
#include "runtime/core/Property.h"
#include "runtime/core/Text.h"
#include "runtime/geometry/MeshImport.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellLocator.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace kage::studio::viewport {

/**
 * One mesh file: its vtkPolyData, drawn once per entity using it by ONE instanced actor, and a
 * cell locator for exact picking in the mesh's own coordinates. No data when the file could not
 * be read.
 */
struct LoadedMesh {
    vtkSmartPointer<vtkPolyData> data;
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkCellLocator> locator; // built at the first pick
    std::array<double, 6> bounds{};
    int colour = 0;
};

namespace {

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

/** The instanced actor of a mesh file: a position, quaternion (w x y z), scale and colour each. */
vtkSmartPointer<vtkActor> instancedActor(vtkPolyData* data) {
    vtkNew<vtkGlyph3DMapper> mapper;
    mapper->SetSourceData(data);
    mapper->SetOrientationArray("orientation");
    mapper->SetOrientationModeToQuaternion();
    mapper->SetScaleArray("scale");
    mapper->SetScaleModeToScaleByVectorComponents();
    mapper->SetScaling(true);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUsePointData();
    mapper->ScalarVisibilityOn();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->PickableOff(); // picked by our own ray cast (pickMesh)
    return actor;
}

/** The per-instance arrays of one mesh file's actor. */
struct Instances {
    vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
    vtkSmartPointer<vtkDoubleArray> orientation = vtkSmartPointer<vtkDoubleArray>::New();
    vtkSmartPointer<vtkDoubleArray> scale = vtkSmartPointer<vtkDoubleArray>::New();
    vtkSmartPointer<vtkUnsignedCharArray> colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    Instances() {
        orientation->SetNumberOfComponents(4);
        orientation->SetName("orientation");
        scale->SetNumberOfComponents(3);
        scale->SetName("scale");
        colours->SetNumberOfComponents(3);
        colours->SetName("colours");
    }
    void add(const Entry& entry, const double* colour) {
        points->InsertNextPoint(entry.pose.position.x, entry.pose.position.y,
                                entry.pose.position.z);
        glm::quat q = glm::normalize(entry.pose.rotation);
        orientation->InsertNextTuple4(q.w, q.x, q.y, q.z);
        scale->InsertNextTuple3(entry.pose.scale.x, entry.pose.scale.y, entry.pose.scale.z);
        unsigned char rgb[3] = {(unsigned char)(colour[0] * 255), (unsigned char)(colour[1] * 255),
                                (unsigned char)(colour[2] * 255)};
        colours->InsertNextTypedTuple(rgb);
    }
};

/**
 * Typed reads of an entity's effective values (its own overrides over its template's), and the
 * components it has.
 */
class EntityReader {
public:
    EntityReader(const model::Document& document, const scene::SceneEntity& entity)
        : m_document(document), m_entity(entity) {
        if (!entity.templateName.empty()) {
            core::Diagnostics ignored;
            if (const scene::ResolvedTemplate* resolved =
                    document.templates().resolve(entity.templateName, ignored))
                for (const scene::ComponentDecl& c : resolved->components)
                    m_components.emplace_back(c.name, c.type);
        }
        for (const scene::SceneComponent& c : entity.components)
            if (!c.type.empty()) m_components.emplace_back(c.name, c.type);
    }
    /** The name of the first component of a type, or "". */
    std::string find(const char* type) const {
        for (const auto& [component, t] : m_components)
            if (t == type) return component;
        return {};
    }
    std::string text(const std::string& component, const char* property) const {
        return scene::effectiveValueText(m_entity, component, property, m_document.templates())
            .value_or("");
    }
    template <class T>
    T value(const std::string& component, const char* property, T fallback,
            core::PropertyKind kind) const {
        auto parsed = core::parseValue(kind, text(component, property));
        return parsed && std::holds_alternative<T>(*parsed) ? std::get<T>(*parsed) : fallback;
    }
    float number(const std::string& component, const char* property, float fallback) const {
        auto parsed = core::parseDouble(text(component, property));
        return parsed ? float(*parsed) : fallback;
    }

private:
    const model::Document& m_document;
    const scene::SceneEntity& m_entity;
    std::vector<std::pair<std::string, std::string>> m_components; // name, type
};

/** A guard's perception and the routes it walks (what model::routesOfGuard finds). */
void readGuard(Entry& entry, const QString& name, const EntityReader& e, const std::string& agent,
               const model::Document& document) {
    entry.sightRadius = e.number(agent, "sightRadius", 0);
    entry.halfAngle = e.number(agent, "peripheralHalfAngle", 0);
    entry.hearing = model::hearingRadius(e.number(agent, "hearingThreshold", 1));
    // Resolved when drawing: its own PatrolRoute, and the entities its Agent's values name
    // (`Route1`, `@Route1`, `@Route1.Route`).
    entry.routes.clear();
    if (!e.find("PatrolRoute").empty()) entry.routes << name;
    if (const scene::ComponentType* type = document.registries().componentTypes.find("Agent"))
        for (const scene::PropertyDesc& property : type->properties) {
            QString value = toQt(e.text(agent, property.name.c_str())).trimmed();
            if (value.startsWith('@')) value = value.mid(1).section('.', 0, 0);
            if (!value.isEmpty() && value != name && !entry.routes.contains(value))
                entry.routes << value;
        }
}

Kind kindOf(const EntityReader& e, bool hasLoadedMesh) {
    if (hasLoadedMesh) return Kind::Mesh;
    if (!e.find("PlayerStart").empty()) return Kind::PlayerStart;
    if (!e.find("Camera").empty()) return Kind::Camera;
    if (!e.find("Light").empty()) return Kind::Light;
    if (!e.find("SoundSource").empty()) return Kind::Sound;
    return Kind::Marker;
}

} // namespace

glm::vec3 iconCentre(const Entry& entry) {
    return entry.pose.position + glm::vec3(0, 0.35f, 0);
}

glm::vec3 waypointHandle(const ai::Waypoint& waypoint) {
    return waypoint.position + glm::vec3(0, 0.15f, 0);
}

int lodLevel(const Entry& entry, std::optional<double> lodDistance) {
    if (!entry.hasMesh || !lodDistance) return -1;
    return model::lodLevel(entry.lod, *lodDistance);
}

SceneActors::SceneActors(model::Document& document, vtkRenderer& renderer,
                         const ViewportCamera& camera)
    : m_document(document), m_renderer(renderer), m_camera(camera) {}

SceneActors::~SceneActors() = default;

LoadedMesh* SceneActors::mesh(const std::string& assetPath) {
    std::string error;
    auto file = m_document.files().tryResolve(assetPath, &error);
    if (!file) {
        core::log(core::LogLevel::Warning, "studio", "mesh `" + assetPath + "`: " + error);
        return nullptr;
    }
    auto it = m_meshes.find(*file);
    if (it == m_meshes.end()) {
        core::Diagnostics diagnostics;
        auto loaded = std::make_unique<LoadedMesh>();
        if (auto imported = geometry::importMesh(*file, diagnostics, assetPath)) {
            loaded->data = toPolyData(*imported);
            loaded->data->GetBounds(loaded->bounds.data());
            loaded->colour = int(m_meshes.size() % std::size(kPalette));
            loaded->actor = instancedActor(loaded->data);
            m_renderer.AddActor(loaded->actor);
        } else {
            core::log(core::LogLevel::Warning, "studio", diagnostics.toString());
        }
        it = m_meshes.emplace(*file, std::move(loaded)).first;
    }
    return it->second->data ? it->second.get() : nullptr;
}

void SceneActors::update(const QString& name, const scene::SceneEntity* known) {
    const scene::SceneEntity* found = known ? known : m_document.entity(name);
    auto existing = m_entries.find(name);
    m_batchesDirty = true;
    std::optional<EntityReader> reader;
    if (found) reader.emplace(m_document, *found);
    std::string transform = reader ? reader->find("Transform") : std::string();
    if (transform.empty()) { // nothing to place
        if (existing != m_entries.end()) remove(existing);
        return;
    }
    const EntityReader& e = *reader;
    Entry& entry = existing != m_entries.end() ? existing->second : m_entries[name];
    entry.pose.position =
        e.value<glm::vec3>(transform, "position", glm::vec3(0), core::PropertyKind::Vec3);
    entry.pose.rotation =
        e.value<glm::quat>(transform, "rotation", glm::quat(1, 0, 0, 0), core::PropertyKind::Quat);
    entry.pose.scale =
        e.value<glm::vec3>(transform, "scale", glm::vec3(1), core::PropertyKind::Vec3);
    entry.selected = m_document.selection().contains(name);

    LoadedMesh* loaded = nullptr;
    entry.visible = true;
    entry.lod = {};
    entry.hasMesh = false;
    if (std::string meshComponent = e.find("Mesh"); !meshComponent.empty()) {
        entry.hasMesh = true;
        std::string asset = e.text(meshComponent, "mesh");
        if (!asset.empty()) loaded = mesh(asset);
        entry.visible = e.text(meshComponent, "visible") != "false";
        entry.lod = model::lodSwitching(
            [&](const std::string& property) { return e.text(meshComponent, property.c_str()); });
    }
    entry.kind = kindOf(e, loaded != nullptr);
    if (entry.mesh || loaded) m_meshesDirty = true;
    entry.mesh = entry.kind == Kind::Mesh ? loaded : nullptr;

    std::string agent = e.find("Agent");
    entry.guard = !agent.empty();
    if (entry.guard) readGuard(entry, name, e, agent, m_document);
    std::string trigger = e.find("TriggerVolume");
    entry.trigger = !trigger.empty();
    if (entry.trigger) {
        entry.extents =
            e.value<glm::vec3>(trigger, "extents", glm::vec3(1), core::PropertyKind::Vec3);
        entry.filter = toQt(e.text(trigger, "filter"));
    }
    std::string route = e.find("PatrolRoute");
    entry.routeComponent = toQt(route);
    if (!route.empty()) {
        entry.routeType = model::routeType(m_document, name, entry.routeComponent);
        entry.waypoints = model::waypoints(m_document, name, entry.routeComponent);
    } else {
        entry.waypoints.clear();
    }
}

void SceneActors::remove(Entries::iterator it) {
    if (it->second.mesh) m_meshesDirty = true;
    m_entries.erase(it);
    m_batchesDirty = true;
}

void SceneActors::rebuild() {
    m_entries.clear();
    m_meshesDirty = true;
    for (const auto* list : {&m_document.scene().primary, &m_document.scene().entities})
        for (const scene::SceneEntity& e : *list)
            update(toQt(e.name), &e);
    m_batchesDirty = true;
}

void SceneActors::selectionChanged(const QStringList& selection) {
    for (auto& [name, entry] : m_entries) {
        bool selected = selection.contains(name);
        if (selected != entry.selected) {
            entry.selected = selected;
            if (entry.mesh) m_meshesDirty = true;                  // its instance's colour
            if (!entry.mesh || entry.guard) m_batchesDirty = true; // icons, boxes, routes, cones
        }
    }
}

const Entry* SceneActors::find(const QString& name) const {
    auto it = m_entries.find(name);
    return it == m_entries.end() ? nullptr : &it->second;
}

Entry* SceneActors::find(const QString& name) {
    auto it = m_entries.find(name);
    return it == m_entries.end() ? nullptr : &it->second;
}

void SceneActors::setPose(const QString& name, const model::Pose& pose) {
    Entry* entry = find(name);
    if (!entry) return;
    entry->pose = pose;
    if (entry->mesh) m_meshesDirty = true;
}

void SceneActors::setTriggerBox(const QString& name, const model::TriggerBox& box) {
    Entry* entry = find(name);
    if (!entry) return;
    entry->pose.position = box.position;
    entry->pose.rotation = box.rotation;
    entry->extents = box.extents;
    m_batchesDirty = true;
}

void SceneActors::syncMeshes(std::optional<double> lodDistance) {
    if (!m_meshesDirty) return;
    m_meshesDirty = false;
    std::map<LoadedMesh*, Instances> groups;
    for (auto& [file, loaded] : m_meshes)
        if (loaded->data) groups[loaded.get()];
    for (const auto& [name, entry] : m_entries) {
        if (!entry.mesh || !entry.visible) continue;
        const double* colour = kPalette[entry.mesh->colour];
        if (lodDistance)
            colour = kLodColours[std::clamp(lodLevel(entry, lodDistance), 0, 3)];
        else if (entry.selected)
            colour = kHighlight;
        groups[entry.mesh].add(entry, colour);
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

int SceneActors::meshEntityCount() const {
    int count = 0;
    for (const auto& [name, entry] : m_entries)
        count += entry.mesh ? 1 : 0;
    return count;
}

int SceneActors::loadedMeshCount() const {
    int count = 0;
    for (const auto& [file, mesh] : m_meshes)
        count += mesh->data ? 1 : 0;
    return count;
}

std::array<double, 6> SceneActors::worldBounds(const Entry& entry) const {
    return transformedBounds(poseMatrix(entry.pose), entry.mesh->bounds);
}

std::optional<std::pair<QString, double>> SceneActors::pickMesh(const Ray& ray,
                                                                const QString& ignore) const {
    const glm::dvec3 o = ray.origin, d = ray.direction;
    std::optional<std::pair<QString, double>> best;
    for (const auto& [name, entry] : m_entries) {
        if (!entry.mesh || !entry.visible || name == ignore) continue;
        glm::dmat4 inverse = glm::inverse(glm::dmat4(poseMatrix(entry.pose)));
        glm::dvec3 lo = glm::dvec3(inverse * glm::dvec4(o, 1)),
                   ld = glm::dvec3(inverse * glm::dvec4(d, 0));
        // The mesh's box first (slabs), then its triangles.
        auto span = rayBoxSpan(lo, ld, entry.mesh->bounds);
        if (!span || (best && span->first > best->second)) continue;
        auto [t0, t1] = *span;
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

std::optional<glm::vec3> SceneActors::centre(const QString& name) const {
    const Entry* entry = find(name);
    if (!entry) return std::nullopt;
    if (entry->mesh) {
        auto b = worldBounds(*entry);
        return glm::vec3(float((b[0] + b[1]) / 2), float((b[2] + b[3]) / 2),
                         float((b[4] + b[5]) / 2));
    }
    if (entry->trigger) return entry->pose.position;
    return iconCentre(*entry);
}

std::optional<std::array<double, 6>>
SceneActors::selectionBounds(const QStringList& selection) const {
    std::array<double, 6> bounds{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
    bool any = false;
    for (const QString& name : selection) {
        const Entry* entry = find(name);
        if (!entry) continue;
        std::array<double, 6> b;
        if (entry->mesh) {
            b = worldBounds(*entry);
        } else {
            glm::vec3 c = *centre(name);
            glm::vec3 r = entry->trigger ? entry->extents : glm::vec3(0.5f);
            double half = std::max({r.x, r.y, r.z});
            for (std::size_t i = 0; i < 3; ++i) {
                b[2 * i] = c[int(i)] - half;
                b[2 * i + 1] = c[int(i)] + half;
            }
        }
        for (std::size_t i = 0; i < 6; i += 2) {
            bounds[i] = std::min(bounds[i], b[i]);
            bounds[i + 1] = std::max(bounds[i + 1], b[i + 1]);
        }
        any = true;
    }
    if (!any) return std::nullopt;
    return bounds;
}

glm::dvec3 SceneActors::surfaceAt(QPointF at, const QString& ignore) const {
    Ray ray = m_camera.ray(at);
    if (auto hit = pickMesh(ray, ignore)) return ray.origin + ray.direction * hit->second;
    if (auto ground = rayPlane(ray.origin, ray.direction, glm::dvec3(0), glm::dvec3(0, 1, 0)))
        return *ground;
    return ray.origin + ray.direction * 10.0;
}

QString SceneActors::pick(QPointF at) const {
    QString best;
    double bestDistance = 10.0;
    const glm::dvec2 cursor(at.x(), at.y());
    auto consider = [&](const QString& name, glm::vec3 point) {
        if (auto p = m_camera.project(point))
            if (double distance = screenDistance({p->x(), p->y()}, cursor);
                distance < bestDistance) {
                best = name;
                bestDistance = distance;
            }
    };
    for (const auto& [name, entry] : m_entries) {
        if (!entry.visible) continue;
        if (entry.kind != Kind::Mesh && !entry.trigger) consider(name, iconCentre(entry));
        for (const ai::Waypoint& w : entry.waypoints)
            consider(name, waypointHandle(w));
    }
    if (!best.isEmpty()) return best;
    Ray ray = m_camera.ray(at);
    double nearest = 1e300;
    if (auto hit = pickMesh(ray)) std::tie(best, nearest) = *hit;
    for (const auto& [name, entry] : m_entries)
        if (entry.trigger)
            if (auto t = rayOrientedBox(ray.origin, ray.direction, entry.pose.position,
                                        entry.pose.rotation, entry.extents);
                t && *t < nearest) {
                nearest = t.value();
                best = name;
            }
    return best;
}

} // namespace kage::studio::viewport
