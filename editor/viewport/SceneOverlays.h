#pragma once

#include "editor/viewport/SceneActors.h"

#include <vtkSmartPointer.h>

#include <array>
#include <optional>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace kage::studio::viewport {

/**
 * What the view draws over and around the entities, batched: one actor per kind whatever the
 * entity count. Icons for lights, sounds, cameras, player starts and other placed entities
 * (glyphs), trigger volumes as translucent boxes coloured by their filter, patrol routes with a
 * handle per waypoint and their direction arrows, a line from each guard to the routes it walks,
 * guards' sight cones and hearing radii (the perception overlays; past 64 guards only the
 * selected ones' cones are filled), the ground grid, and the LOD preview's legend.
 *
 * The constructor adds its actors to the renderer in drawing order; sync() rebuilds every batch
 * from the entries.
 */
class SceneOverlays {
public:
    explicit SceneOverlays(vtkRenderer& renderer);
    ~SceneOverlays();
    SceneOverlays(const SceneOverlays&) = delete;
    SceneOverlays& operator=(const SceneOverlays&) = delete;

    /** Rebuilds the batches from the entries. */
    void sync(const Entries& entries, const WaypointPick& picked);

    bool perceptionShown() const { return m_perception; }
    /** Shows or hides the sight cones and hearing radii (drawn at the next sync()). */
    void setPerceptionShown(bool shown) { m_perception = shown; }

    /** The LOD preview's distance (meshes are coloured by SceneActors::syncMeshes). */
    std::optional<double> lodPreview() const { return m_lodDistance; }
    /** Sets the distance and shows its legend, or hides it. */
    void setLodPreview(std::optional<double> distance);

private:
    void makeIconShapes();
    void makeActors(vtkRenderer& renderer);
    void makeGrid(vtkRenderer& renderer);
    void makeLegend(vtkRenderer& renderer);

    std::array<vtkSmartPointer<vtkPolyData>, kIconKinds> m_iconSources;
    std::array<vtkSmartPointer<vtkActor>, kIconKinds> m_iconActors;
    vtkSmartPointer<vtkPolyData> m_handleSource;
    vtkSmartPointer<vtkActor> m_triggerFaces, m_triggerEdges, m_routeLines, m_waypointHandles,
        m_perceptionFill, m_perceptionLines, m_grid;
    std::array<vtkSmartPointer<vtkTextActor>, 5> m_legend;
    bool m_perception = true;
    std::optional<double> m_lodDistance;
};

} // namespace kage::studio::viewport
