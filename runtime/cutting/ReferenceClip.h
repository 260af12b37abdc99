#pragma once

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/Mesh.h"

#include <cstddef>
#include <memory>
#include <string>

namespace kage::cutting::reference {

/** What CGAL's clip gives on each side of a plane. */
struct ClipCounts {
    bool ok = true;
    std::string problem;
    std::size_t above = 0; // components with non-zero volume on the side the normal points to
    std::size_t below = 0;
    double aboveVolume = 0, belowVolume = 0;
};

/**
 * The reference the cutter is measured and checked against: CGAL 5.5
 * Polygon_mesh_processing::clip(mesh, plane, clip_volume(true)) run once per side (the plane
 * and its opposite), then split_connected_components on each result. Only components of
 * positive volume count as pieces: a shell of negative volume is the cavity of a hollow object
 * (PlaneCutter keeps it inside the piece around it) and a zero-volume one is a flat sliver where
 * a face lies in the plane.
 *
 * The mesh is converted once (welded points, so UV seams do not open it); each clip works on a
 * copy. CGAL stays inside this file's implementation.
 *
 * \code
 * reference::ReferenceClipper clipper(mesh);
 * ClipCounts counts = clipper.pieceCounts(plane);
 * double ms = clipper.timedClipBothSides(plane);   // the two clips only, copies excluded
 * \endcode
 */
class ReferenceClipper {
public:
    explicit ReferenceClipper(const geometry::Mesh& mesh);
    ~ReferenceClipper();

    bool valid() const;
    ClipCounts pieceCounts(const CutPlane& plane) const;
    /** Milliseconds for the two clips (the copies they work on are made before the clock starts).
     */
    double timedClipBothSides(const CutPlane& plane) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/** ReferenceClipper(mesh).pieceCounts(plane). */
ClipCounts cgalClipPieceCounts(const geometry::Mesh& mesh, const CutPlane& plane);

} // namespace kage::cutting::reference
