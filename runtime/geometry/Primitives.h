#pragma once

#include "runtime/geometry/Mesh.h"

#include <string>

namespace kage::geometry {

/** Options shared by the generators. */
struct PrimitiveOptions {
    /** true: render-ready, with UVs and tangents; vertices are duplicated along UV seams (and
     *  along the hard edges of a box), as an artist's export would be. false: one vertex per
     *  position, smooth normals, no UVs. Both variants have the same (closed) topology. */
    bool uvSeams = true;
    std::string submeshName = "";
    std::string material = "";
};

/**
 * Closed, consistently oriented (counter-clockwise from outside) test and gameplay meshes.
 * Positions shared between faces are computed by one formula, so they are bit-identical and
 * Topology welds them; every generator's output is closed and manifold for any valid counts
 * (counts below the minimum are raised to it). Centred on the origin, y up.
 *
 * \code
 * Mesh donut = makeTorus(1.0f, 0.25f, 64, 32);           // 4096 triangles, genus 1
 * Mesh crate = makeBox({2, 1, 1}, 4, {.uvSeams = false}); // 4x4 quads per face, welded
 * \endcode
 */
/** Axis-aligned box of full extents `size`, each face a segments x segments grid. */
Mesh makeBox(glm::vec3 size = {1, 1, 1}, int segments = 1, const PrimitiveOptions& options = {});
/** UV sphere: `segments` around y (>= 3), `rings` from pole to pole (>= 2). */
Mesh makeSphere(float radius = 0.5f, int segments = 32, int rings = 16,
                const PrimitiveOptions& options = {});
/** Torus around y: ring radius `majorRadius`, tube radius `minorRadius`. 2 * major * minor
 * triangles. */
Mesh makeTorus(float majorRadius = 1.0f, float minorRadius = 0.25f, int majorSegments = 48,
               int minorSegments = 24, const PrimitiveOptions& options = {});
/** Thick-walled pipe along y: outer and inner walls joined by two annular caps (closed, genus 1).
 */
Mesh makeTube(float outerRadius = 0.5f, float innerRadius = 0.3f, float height = 1.0f,
              int segments = 32, int heightSegments = 1, const PrimitiveOptions& options = {});

/** Merges vertices with bit-identical positions into one (normals averaged and renormalised,
 *  per-corner attributes such as UVs and tangents dropped). Topology is unchanged. */
void weldPositions(Mesh& mesh);

/** Volume enclosed by a closed, outward-oriented mesh (divergence theorem; negative when the
 *  mesh is inside out, meaningless when it is open). */
double signedVolume(const Mesh& mesh);
/** Total triangle area. */
double surfaceArea(const Mesh& mesh);

} // namespace kage::geometry
