#pragma once

#include "editor/model/LevelEdits.h"
#include "editor/viewport/ViewportMath.h"

#include <QPointF>
#include <QString>
#include <QStringList>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class vtkRenderer;

namespace kage::scene {
struct SceneEntity;
}

namespace kage::studio::model {
class Document;
}

namespace kage::studio::viewport {

class ViewportCamera;

/** How an entity is drawn: its mesh, or one of the icons (Marker .. PlayerStart). */
enum class Kind { Mesh, Marker, Light, Sound, Camera, PlayerStart };
inline constexpr int kIconKinds = 5; // Marker .. PlayerStart

/** One mesh file's geometry and instanced actor (defined in SceneActors.cpp). */
struct LoadedMesh;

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
using Entries = std::map<QString, Entry>; // by entity name

/** The waypoint the route tool has picked (its handle is drawn highlighted). */
struct WaypointPick {
    QString route;
    int index = -1;
};

/** Where an icon or marker sits: a little above the entity's position. */
glm::vec3 iconCentre(const Entry& entry);
/** Where a waypoint's handle is drawn and picked: a little above the waypoint. */
glm::vec3 waypointHandle(const ai::Waypoint& waypoint);
/** The LOD level the preview colours an entity by (model::lodLevel), or -1 without a Mesh. */
int lodLevel(const Entry& entry, std::optional<double> lodDistance);

/**
 * The scene as the view draws it: an Entry per placed entity, read from the document, and the
 * mesh files with their instanced actors, picked by an exact ray cast per instance.
 *
 * Each mesh file is one vtkPolyData drawn once per entity using it by ONE actor
 * (vtkGlyph3DMapper: a position, quaternion, scale and colour per instance), and a cell locator
 * built at the first pick. Everything else an entity shows (icons, trigger boxes, routes,
 * perception) is drawn by SceneOverlays from these entries.
 *
 * Edits mark what is stale: syncMeshes() rebuilds the instances when meshes are dirty, and the
 * viewport redraws the overlays when takeBatchesDirty() says so.
 */
class SceneActors {
public:
    SceneActors(model::Document& document, vtkRenderer& renderer, const ViewportCamera& camera);
    ~SceneActors();
    SceneActors(const SceneActors&) = delete;
    SceneActors& operator=(const SceneActors&) = delete;

    // --- reading the document ---
    /** Every entity again (a scene was opened or entities were added or removed). */
    void rebuild();
    /** Creates, updates or removes what the view shows of one entity, from the document. */
    void update(const QString& name, const scene::SceneEntity* known = nullptr);
    /** Marks entries selected or not; marks what shows it stale. */
    void selectionChanged(const QStringList& selection);

    const Entries& entries() const { return m_entries; }
    const Entry* find(const QString& name) const;
    Entry* find(const QString& name);
    /** A live pose during a drag (not in the document yet). */
    void setPose(const QString& name, const model::Pose& pose);
    /** A trigger volume's live box during a drag. */
    void setTriggerBox(const QString& name, const model::TriggerBox& box);

    void markMeshesDirty() { m_meshesDirty = true; }
    void markBatchesDirty() { m_batchesDirty = true; }
    /** True once after something the overlays draw changed. */
    bool takeBatchesDirty() { return std::exchange(m_batchesDirty, false); }
    /** Mesh instances, coloured by file, selection or (with a distance) LOD level. */
    void syncMeshes(std::optional<double> lodDistance);

    /** Entities drawn with a mesh, and distinct mesh files loaded. */
    int meshEntityCount() const;
    int loadedMeshCount() const;

    // --- geometry and picking ---
    /** World-space centre of an entity's shape (its bounds), or nullopt. */
    std::optional<glm::vec3> centre(const QString& name) const;
    /** The bounds F frames for a selection, or nullopt when nothing of it is placed. */
    std::optional<std::array<double, 6>> selectionBounds(const QStringList& selection) const;
    /** The entity under a point: icons and waypoint handles first (within 10 px), then the
     * nearest surface (meshes and trigger boxes). */
    QString pick(QPointF at) const;
    /** The surface point under the cursor: a mesh, else the ground plane y = 0, else 10 m ahead. */
    glm::dvec3 surfaceAt(QPointF at, const QString& ignore = {}) const;

private:
    LoadedMesh* mesh(const std::string& assetPath);
    void remove(Entries::iterator it);
    std::array<double, 6> worldBounds(const Entry& entry) const;
    /** The nearest mesh an eye ray hits: the entity and the ray parameter, exact per triangle. */
    std::optional<std::pair<QString, double>> pickMesh(const Ray& ray,
                                                       const QString& ignore = {}) const;

    model::Document& m_document;
    vtkRenderer& m_renderer;
    const ViewportCamera& m_camera;
    std::map<std::string, std::unique_ptr<LoadedMesh>> m_meshes; // by resolved file
    Entries m_entries;
    bool m_batchesDirty = true, m_meshesDirty = true;
};

} // namespace kage::studio::viewport
