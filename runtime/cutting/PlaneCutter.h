#pragma once

#include "runtime/geometry/Bounds.h"
#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/Topology.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kage::cutting {

/**
 * An infinite cutting plane in the mesh's own (object) coordinates: a point on it and a normal
 * of any non-zero length.
 *
 * Sign convention (the one used everywhere in kage::cutting): with n the normalised normal,
 * s(x) = dot(n, x - point) is the signed distance. A point is *above* when s > tol, *below*
 * when s < -tol and *on* the plane otherwise (tol: CutOptions::onPlaneTolerance). "Above" is the
 * side the normal points to. Vertices on the plane belong to both sides. A face lying in the
 * plane goes with the side its outward normal points away from: a face facing +n bounds solid
 * below it, so it stays with the piece below (and a face facing -n with the piece above).
 */
struct CutPlane {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};

    /** The plane given in world space, expressed in the coordinates of an object placed with
     *  `objectToWorld` (any invertible affine transform, non-uniform scale included). */
    static CutPlane fromWorld(const glm::dvec3& worldPoint, const glm::dvec3& worldNormal,
                              const glm::dmat4& objectToWorld);
};

/** The rectangle of the texture reserved for cut surfaces (per cuttable object); the thesis
 *  reserved the bottom-left 0-0.03 square. */
struct UvRegion {
    glm::vec2 min{0.0f, 0.0f};
    glm::vec2 max{0.03f, 0.03f};
};

struct CutOptions {
    /** Where cap UVs go: the whole cut surface is scaled uniformly (aspect ratio kept) into it. */
    UvRegion capUvRegion;
    /** The object's fixed point in object coordinates; the piece holding it stays static. */
    std::optional<glm::dvec3> fixedPoint;
    /** Mass of the whole object; each piece gets the share of its volume. */
    double mass = 1.0;
    /** |s| at or below this counts as on the plane. Negative: 2^-20 times the mesh's size in
     *  its local frame (Topology::halfExtent, half its bounds' largest side), which snaps
     *  vertices that float rounding left a hair off the plane instead of cutting slivers next
     *  to them, and at least the float spacing at the mesh's largest absolute coordinate (a
     *  mesh far from the origin, where floats are coarse: a written cut point then cannot
     *  round onto a vertex off the plane). */
    double onPlaneTolerance = -1.0;
};

enum class CutSide : std::uint8_t { Below = 0, Above = 1 };

/** One connected piece of a cut, render-ready, with what physics and effects need. */
struct CutPiece {
    geometry::Mesh mesh;
    CutSide side = CutSide::Below;
    /** A solid's boundary: watertight (every edge in two triangles) and consistently oriented,
     *  as the mesh reads back (geometry::Topology of `mesh`). True for every piece of a closed,
     *  consistently oriented input; false where an open input's boundary, an uncapped cut
     *  chain or loop, or a flipped input triangle reaches the piece. */
    bool closed = false;
    double volume = 0;            // object units^3, of `mesh` (meaningless when !closed)
    double mass = 0;              // CutOptions::mass * volume / sum of piece volumes
    glm::dvec3 centerOfMass{0.0}; // of the enclosed volume, uniform density
    bool holdsFixedPoint = false; // this piece holds CutOptions::fixedPoint and stays static
    bool hasCap = false;          // the piece got cut surface
    glm::dvec3 capCenter{0.0};    // area centroid of its cut surface (where particles start)
    double capArea = 0;
    std::uint32_t capTriangleCount = 0; // the cap is the last capTriangleCount triangles of mesh
    geometry::Aabb bounds;
};

/** What a cut produced. On error (`ok == false`) nothing else is meaningful. */
struct CutResult {
    bool ok = true;
    std::string error; // e.g. the location of a non-manifold edge

    /** False when the plane cut nothing (it missed, or only touched the surface): `pieces`
     *  then holds the input as its single piece. */
    bool cut = false;
    /** Above pieces first, then below; on each side by descending volume. */
    std::vector<CutPiece> pieces;
    std::uint32_t capLoops = 0;   // closed cut loops that were capped
    std::uint32_t holes = 0;      // of those, loops inside another loop (the inner wall of a tube)
    std::uint32_t openChains = 0; // cut chains ending on an open boundary, left uncapped
    /** Cut points where loops touch (a vertex on the plane where the surface crosses it more
     *  than once, e.g. a saddle). Pieces that meet only there are separate pieces. */
    std::uint32_t pinchPoints = 0;
    /** Points within the on-plane tolerance but not exactly on the plane, treated as on it
     *  (the pieces then differ from an exact cut by slivers thinner than the tolerance). */
    std::uint32_t snappedPoints = 0;
    bool inputClosed = false;
    /** Human-readable remarks (open input, a moved plane, nested shells). */
    std::vector<std::string> notes;
    /** What makes pieces differ from a clean cut of a solid, each with a place (an input
     *  triangle, a position): an input that is not consistently oriented, a shell that is inside
     *  out, cut loops that cross (a self-intersecting input). The pieces concerned are reported
     *  open (`closed == false`). */
    std::vector<std::string> warnings;
};

/**
 * Cuts a render-ready triangle mesh by an infinite plane into capped pieces, on the flat
 * arrays of geometry::Mesh and its Topology (no half-edge structure is built per cut).
 *
 * Order of work in one cut:
 * 1. every welded point gets its signed distance and side (see CutPlane);
 * 2. triangles wholly on one side are kept as they are; triangles with a corner on the plane or
 *    corners on both sides are split, new vertices interpolating every attribute along the edge
 *    (one new render vertex per side of a UV seam, all at one bit-identical position);
 * 3. cut segments are keyed by topology (crossing edge ids and on-plane point ids), chains that
 *    end on an open boundary are dropped, closed loops go to CapTriangulator (constrained
 *    Delaunay with nesting levels, so nested loops become holes), triangulated once and emitted
 *    mirrored on both sides with normals +n (below) and -n (above) and UVs in the UV region;
 * 4. pieces are the connected components of each side, cap regions joining the components
 *    they close (the inner and outer shell of a hollow box become one piece);
 * 5. per piece: volume, mass share, centre of mass, fixed point, cap centre, bounds.
 *
 * The per-triangle work is two passes over the triangles: one classifies them and joins the
 * points of the uncut ones (union-find); after the cap and one pass over the vertices that numbers
 * each piece's input vertices, one writes every piece's triangles and sums its volume and moment
 * (except for the uncut triangles of one piece of a closed input, whose sums are the input's,
 * Topology::volumeSums, less the rest). A piece's vertices are the input vertices its triangles
 * use, in input order, then the vertices the cut made (copies of on-plane vertices and edge
 * crossings as its triangles need them, then the cap's); its triangles keep the input order
 * (split triangles where they were), then the cap.
 *
 * Input requirements: a valid Mesh layout, finite positions, no non-manifold edges (edges with
 * three or more triangles are rejected with their location). Open meshes are cut; only loops
 * that close are capped and `notes` says so. The cap is filled by winding number, the loops
 * directed by the surface's orientation: the wall of a hollow object (a shell facing inward)
 * is a hole, and shells facing the same way nested one in another (an eye inside a head) are
 * each capped by their own loop, in one piece. Where the loops do not bound a solid (they
 * cross: a self-intersecting input; a loop runs clockwise outside every other: an inside-out
 * shell; a flipped triangle breaks a loop's direction) the cut surface is not capped, the
 * pieces it would close are open and `warnings` says where. Pieces of an input that is not
 * consistently oriented, or whose cut points round to one float position, are checked on
 * their finished meshes, so `closed` and `volume` are always those of the mesh written.
 *
 * Precision: the work is done in the mesh's local frame (tolerance, distances, the cap's 2D
 * frame and the mass sums in double, relative to its bounds centre), so a mesh far from the
 * origin cuts as the same mesh does at the origin. Only the written cut points are rounded to
 * 32-bit floats: points that round to one position are welded (as the written mesh would weld
 * them), a crossing that rounds onto a vertex puts that vertex on the plane, and a piece that
 * rounding would still leave open moves the plane by a few float spacings (`notes` says so).
 * Documented range: the float spacing at the mesh's largest absolute coordinate must be at
 * most 1/128 of its size (the largest side of its bounds): a 1-unit mesh up to 131072 units
 * from the origin, a 10-unit one up to about 1e6. Past that the cut is refused with an error
 * (pieces smaller than a few float spacings cannot be told apart there). Degenerate triangles
 * (corners welding to fewer than three points) are dropped. Pieces that touch only at a vertex
 * lying on the plane are separate pieces; components joined through a non-manifold (bowtie) vertex
 * off the plane stay one. A closed shell of negative volume that the plane misses (the cavity of a
 * hollow object) joins the piece around it. A plane that contains a concave edge with both faces on
 * one side (the pieces there would touch along that edge only, a non-manifold solid) is moved along
 * its normal by a few tolerances and the cut redone; `notes` says so.
 *
 * A PlaneCutter keeps its scratch buffers between cuts; use one per thread.
 *
 * \code
 * PlaneCutter cutter;
 * CutPlane plane = CutPlane::fromWorld(bladePoint, bladeNormal, entityTransform);
 * CutResult result = cutter.cut(mesh, plane, {.fixedPoint = anchor});
 * for (CutPiece& piece : result.pieces)
 *     spawn(std::move(piece.mesh), piece.mass, piece.holdsFixedPoint, piece.capCenter);
 * \endcode
 */
class PlaneCutter {
public:
    PlaneCutter();
    ~PlaneCutter();
    PlaneCutter(PlaneCutter&&) noexcept;
    PlaneCutter& operator=(PlaneCutter&&) noexcept;

    /** Cuts with the mesh's cached topology (Mesh::topology(), which rehashes the arrays to check
     * its cache). */
    CutResult cut(const geometry::Mesh& mesh, const CutPlane& plane,
                  const CutOptions& options = {});
    /** Cuts with a topology the caller keeps for this mesh (built by Topology::build(mesh)). */
    CutResult cut(const geometry::Mesh& mesh, const geometry::Topology& topology,
                  const CutPlane& plane, const CutOptions& options = {});

private:
    CutResult cutAttempt(const geometry::Mesh& mesh, const geometry::Topology& topology,
                         const CutPlane& plane, const CutOptions& options, int attempt);

    struct Scratch;
    std::unique_ptr<Scratch> m_scratch;
};

/** Signed volume and centre of mass of a closed, outward-oriented mesh (divergence theorem,
 *  in double, relative to `reference` for accuracy far from the origin). */
struct MassProperties {
    double volume = 0;
    glm::dvec3 centerOfMass{0.0};
};
MassProperties computeMassProperties(const geometry::Mesh& mesh,
                                     const glm::dvec3& reference = glm::dvec3(0.0));

/** Generalised winding number of `point` with respect to the mesh: ~1 inside a closed
 *  outward-oriented mesh, ~0 outside, between on the surface. */
double windingNumber(const geometry::Mesh& mesh, const glm::dvec3& point);

} // namespace kage::cutting
