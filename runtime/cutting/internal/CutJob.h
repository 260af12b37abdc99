#pragma once

// Internal to kage_cutting (included by PlaneCutter.cpp only): one attempt of a plane cut as a
// job whose stages PlaneCutter::cutAttempt runs in order. The stages are defined in
// CutStagesSurface.h (sides, split triangles, loops, cap) and CutStagesPieces.h (pieces), all
// in PlaneCutter.cpp's translation unit, so the -O3 of that file covers them.

#include "runtime/cutting/internal/CutBuffers.h"

#include <optional>
#include <string>
#include <vector>

namespace kage::cutting::detail {

/**
 * The state of one cut attempt: its inputs, what each stage leaves for the next, and the result
 * being built. PlaneCutter::cutAttempt runs the stages in this order; a stage that returns false
 * has finished `result` (an error, or the input as the single piece) and the cut stops there.
 *
 * 1. checkInput, classifyPoints: sizes and layout checked, every welded point's side;
 * 2. classifyTriangles: uncut triangles join their points (union-find), the rest are special;
 * 3. splitSpecialTriangles, joinOnPlaneEdges: sub-triangles, cut points and cut segments;
 * 4. peelOpenChains, projectCapPoints, countLoops: the closed loops, in the plane's 2D frame;
 * 5. triangulateCap: one constrained Delaunay triangulation, its regions joining components;
 * 6. preparePieces, numberVertices, writeTriangles, computeCapUvFrame, writeCap, markOpenPieces,
 *    resolveMadeVertices, deriveUncutSums: every piece's vertices, triangles and mass sums;
 * 7. assemblePieces, mergeCavities: the render-ready meshes;
 * 8. orderPieces, findFixedPoint: the order of the report, mass shares and the fixed point.
 *
 * Stages read the scratch buffers through `s`. The hot loops copy what they read into locals
 * first: stores through the output arrays (bytes, ids) may alias the job's members, which
 * would otherwise be reloaded on every iteration.
 */
struct CutJob {
    CutJob(CutScratch& scratch, const geometry::Mesh& mesh, const geometry::Topology& topology,
           const CutPlane& plane, const CutOptions& options)
        : s(scratch), mesh(mesh), topology(topology), plane(plane), options(options) {}

    CutScratch& s;
    const geometry::Mesh& mesh;
    const geometry::Topology& topology;
    const CutPlane& plane;
    const CutOptions& options;
    CutResult result;

    // checkInput, classifyPoints.
    std::size_t vertexCount = 0, triangleCount = 0, pointCount = 0;
    glm::dvec3 n{0.0}; // the unit normal
    double offset = 0; // dot(n, plane.point)
    float maxAbs = 0;  // the topology's largest absolute coordinate
    double tolerance = 0;
    const glm::vec3* pointPositions = nullptr;
    std::size_t above = 0, below = 0, on = 0; // points on each side
    /** The pieces' closedness and figures are taken from their finished meshes (an input that
     *  is not consistently oriented, cut points welded by float rounding). */
    bool verifyPieces = false;
    bool brokenByRounding = false; // checkPieces found a piece that rounding left open

    // classifyTriangles, splitSpecialTriangles.
    const std::uint32_t* trianglePoints = nullptr;
    std::size_t fastTriangles[2] = {0, 0}; // uncut triangles below, above
    std::uint32_t planeNodes = 0; // union-find nodes of triangles lying in the plane (after points)

    // projectCapPoints, triangulateCap.
    glm::dvec3 planeU{0.0}, planeV{0.0}; // the plane's 2D frame (planeU x planeV = n)
    glm::dvec3 capOrigin{0.0};           // its origin: the bounds centre moved onto the plane
    bool capOk = false;
    std::vector<std::uint32_t> regionBelow, regionAbove, regionSubmesh; // per cap region

    // preparePieces, numberVertices, writeTriangles, writeCap.
    std::vector<PieceBuild> builds;
    const std::uint32_t* label = nullptr;  // union-find node -> its root (after flatten)
    std::size_t sideTriangles[2] = {0, 0}; // triangles per side: below, above
    std::size_t capTriangleCount = 0;
    bool sideHasPiece[2] = {false, false};
    bool deriveOnePiece = false, derivedSide = false;
    std::uint32_t derivedPiece = kNone; // the piece whose uncut sums are the input's, less the rest
    std::uint32_t* remap = nullptr;     // input vertex -> its index in its piece (or kNone)
    glm::dvec3 massReference{0.0};
    glm::dvec3* relative = nullptr;              // input vertex positions relative to massReference
    std::uint32_t onlyPiece[2] = {kNone, kNone}; // a side's only piece with input vertices
    std::vector<std::uint32_t> subPiece;         // per sub-triangle
    MassSums otherUncut;                         // uncut triangles outside the derived piece
    MassSums splitInput; // the input triangles that were split, as they were

    // computeCapUvFrame.
    glm::dvec2 capMin{0.0}, capMax{0.0}, regionMin{0.0}, regionMax{0.0};
    double uvScale = 0;

    // The stages, in order.
    bool checkInput();
    bool classifyPoints();
    bool classifyTriangles();
    bool splitSpecialTriangles();
    /** Returns true when the plane touches a concave edge (the cut is then redone, moved). */
    bool joinOnPlaneEdges();
    void weldCutPoints();
    /** False (with the input as the single piece) when the plane only touched the surface. */
    bool beginCut();
    void peelOpenChains();
    void projectCapPoints();
    void countLoops();
    void triangulateCap();
    void joinCapRegions(bool assign);
    void layerCap();
    void warnCap(const std::string& problem, bool hasPoint, const glm::dvec2& where);
    bool preparePieces();
    void numberVertices();
    bool writeTriangles();
    void computeCapUvFrame();
    void writeCap();
    void markOpenPieces();
    void resolveMadeVertices();
    void deriveUncutSums();
    void assemblePieces();
    void mergeCavities();
    void checkPieces();
    void orderPieces();
    void findFixedPoint();

    // Helpers of several stages.
    /** The default on-plane tolerance: 2^-20 of the mesh's size in its local frame (its bounds'
     *  half extent), the same wherever the mesh is. */
    double defaultTolerance() const { return topology.halfExtent() * 0x1p-20; }
    bool fail(std::string message) {
        result.ok = false;
        result.error = std::move(message);
        return false;
    }
    /** The input as the single piece (the plane missed or only touched it). */
    bool wholeMesh();
    std::optional<std::string> checkTriangle(std::size_t t) const;
    std::optional<std::string> checkAllTriangles() const;
    double distanceOf(std::uint32_t p) const {
        const glm::vec3& q = pointPositions[p];
        return n.x * double(q.x) + n.y * double(q.y) + n.z * double(q.z) - offset;
    }
    std::uint32_t cutPointOfPoint(std::uint32_t point, std::uint32_t vertex);
    std::uint32_t cutPointOfEdge(std::uint32_t p, std::uint32_t q, std::uint32_t vp,
                                 std::uint32_t vq, std::uint32_t edge);
    /** The corner for the new vertex on the edge between render vertices va (point pa) and vb. */
    Corner edgeCorner(std::uint32_t cut, std::uint32_t pa, std::uint32_t va,
                      std::uint32_t vb) const {
        const CutPoint& c = s.cutPoints[cut];
        return c.pointA == pa ? Corner{cut, va, vb} : Corner{cut, vb, va};
    }
    static Corner plainCorner(std::uint32_t vertex) { return Corner{kNone, vertex, vertex}; }
    void splitThroughCorner(std::uint32_t t, const std::uint32_t p[3], const std::uint32_t v[3],
                            const int c[3], int onCorner);
    void splitAcross(std::uint32_t t, const std::uint32_t p[3], const std::uint32_t v[3],
                     const int c[3]);
    bool touchesConcaveEdge(std::uint32_t other, const std::uint32_t p[3], int k,
                            CutSide side) const;
    std::uint32_t pieceOfNode(std::uint32_t node, CutSide side);
    std::uint32_t newExtraVertex(std::uint32_t piece, const VertexRecipe& recipe);
    std::uint32_t extraVertex(std::uint32_t piece, const VertexRecipe& recipe, FlatMap::Key key);
    std::uint32_t cornerIndex(std::uint32_t piece, const Corner& corner);
    void writeSubTriangles(const SpecialInfo& info);
    std::uint32_t capVertex(std::uint32_t piece, CutSide side, std::uint32_t capIndex,
                            std::uint32_t cut);
    glm::vec2 capUv(const CutPoint& c) const {
        glm::dvec2 q = regionMin + (c.plane2d - capMin) * uvScale;
        return glm::vec2(glm::clamp(q, regionMin, regionMax));
    }
    geometry::Aabb gatherAttributes(const PieceBuild& b, geometry::Mesh& out) const;
    void assemblePiece(PieceBuild& b, CutPiece& piece, const MassSums& mass);
    void mergeCavity(CutPiece& cavity, CutPiece& host);
};

} // namespace kage::cutting::detail
