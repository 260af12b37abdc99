#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace kage::geometry {

struct Mesh;

/**
 * Adjacency index of a Mesh over *welded* positions: vertices with bit-identical positions
 * (-0 and +0 equal) become one point, so UV and normal seams do not split the topology.
 *
 * Built in linear time (Topology::build, or cached through Mesh::topology()):
 * 1. weld: every vertex gets a point id (`vertexPoint`), points numbered in first-use order;
 * 2. edges: every unordered point pair used by a triangle side, sorted by (low point, high
 *    point), with the triangles that use it (`edgeTriangles`, in triangle order);
 * 3. per triangle, its three edges (`triangleEdges`, side k runs from corner k to k+1);
 * 4. fans: corners around each point joined across 2-triangle edges; a point with more than one
 *    fan is a non-manifold ("bowtie") point;
 * 5. components: triangles joined across shared edges.
 *
 * Classification: an edge with 1 triangle is a boundary edge, 2 a manifold edge, 3+ a
 * non-manifold edge. A mesh is *closed* when it has triangles and no boundary or non-manifold
 * edges, *manifold* when it has no non-manifold edges and no non-manifold points. Triangles whose
 * corners weld to fewer than three points are *degenerate*: they add no edges and are listed.
 *
 * \code
 * const Topology& t = mesh.topology();
 * if (!t.isClosed()) for (std::uint32_t e : t.boundaryEdges()) report(t.edgePoints(e));
 * \endcode
 */
class Topology {
public:
    static constexpr std::uint32_t kNone = 0xffffffffu;

    struct Edge {
        std::uint32_t a = 0, b = 0; // point ids, a < b
    };

    static Topology build(const Mesh& mesh);

    std::size_t pointCount() const { return m_pointPosition.size(); }
    std::size_t edgeCount() const { return m_edges.size(); }
    std::size_t triangleCount() const { return m_triangleEdges.size() / 3; }

    /** Point of each mesh vertex. */
    const std::vector<std::uint32_t>& vertexPoint() const { return m_vertexPoint; }
    std::uint32_t pointOfVertex(std::uint32_t vertex) const { return m_vertexPoint[vertex]; }
    /** Position of a point (that of its first vertex). */
    const glm::vec3& pointPosition(std::uint32_t point) const { return m_pointPosition[point]; }
    /** Largest absolute coordinate of any point (0 without points; NaN coordinates ignored):
     *  the scale of the mesh's float rounding. */
    float maxAbsCoordinate() const { return m_maxAbsCoordinate; }
    /** Half the largest side of the points' bounds (0 without points): the mesh's size in its
     *  local frame, centred on volumeSums().reference, whatever its distance from the origin. */
    double halfExtent() const { return m_halfExtent; }
    /** Six times the signed volume enclosed by the welded surface and its first moment
     *  (sum over non-degenerate triangles of v6 * (a + b + c), corners relative to `reference`,
     *  in double): for a closed, outward-oriented mesh the solid's volume is volume6 / 6 and its
     *  centroid reference + moment / (4 volume6). `reference` is the centre of the points'
     *  bounds (accuracy far from the origin). A cut of a closed mesh into closed pieces splits
     *  these sums exactly among the pieces, which is how the plane cutter gets one piece's
     *  figures without summing its triangles. */
    struct VolumeSums {
        double volume6 = 0;
        glm::dvec3 moment{0.0};
        glm::dvec3 reference{0.0};
    };
    const VolumeSums& volumeSums() const { return m_volumeSums; }
    /** Every vertex is a corner of some non-degenerate triangle. */
    bool everyVertexUsed() const { return m_everyVertexUsed; }
    /** The three point ids of a triangle. */
    glm::uvec3 trianglePoints(std::size_t t) const {
        return {m_trianglePoints[3 * t], m_trianglePoints[3 * t + 1], m_trianglePoints[3 * t + 2]};
    }
    /** All triangles' point ids, three per triangle (what trianglePoints reads), for tight loops.
     */
    std::span<const std::uint32_t> trianglePointIds() const { return m_trianglePoints; }

    const Edge& edge(std::uint32_t e) const { return m_edges[e]; }
    const std::vector<Edge>& edges() const { return m_edges; }
    /** Triangles using edge e, in increasing order. */
    std::span<const std::uint32_t> edgeTriangles(std::uint32_t e) const {
        return {m_edgeTriangles.data() + m_edgeTriangleOffset[e],
                m_edgeTriangleOffset[e + 1] - m_edgeTriangleOffset[e]};
    }
    std::uint32_t edgeTriangleCount(std::uint32_t e) const {
        return m_edgeTriangleOffset[e + 1] - m_edgeTriangleOffset[e];
    }
    /** The triangle across edge e from triangle t, or kNone (boundary, non-manifold, or t not on
     * e). */
    std::uint32_t oppositeTriangle(std::uint32_t e, std::uint32_t t) const;
    /** Edge of triangle t's side k (corner k to corner k+1), kNone when that side is degenerate. */
    std::uint32_t triangleEdge(std::size_t t, int k) const { return m_triangleEdges[3 * t + k]; }
    /** The edge joining two points, or kNone. */
    std::uint32_t findEdge(std::uint32_t p, std::uint32_t q) const;

    bool isBoundaryEdge(std::uint32_t e) const { return edgeTriangleCount(e) == 1; }
    bool isManifoldEdge(std::uint32_t e) const { return edgeTriangleCount(e) <= 2; }

    /** Locations of problems, ascending ids. */
    const std::vector<std::uint32_t>& boundaryEdges() const { return m_boundaryEdges; }
    const std::vector<std::uint32_t>& nonManifoldEdges() const { return m_nonManifoldEdges; }
    const std::vector<std::uint32_t>& nonManifoldPoints() const { return m_nonManifoldPoints; }
    const std::vector<std::uint32_t>& degenerateTriangles() const { return m_degenerateTriangles; }
    /** Manifold edges whose two triangles run it in the same direction (one of them is flipped). */
    const std::vector<std::uint32_t>& inconsistentEdges() const { return m_inconsistentEdges; }

    bool isClosed() const {
        return triangleCount() > m_degenerateTriangles.size() && m_boundaryEdges.empty() &&
               m_nonManifoldEdges.empty();
    }
    bool isManifold() const { return m_nonManifoldEdges.empty() && m_nonManifoldPoints.empty(); }
    bool isConsistentlyOriented() const { return m_inconsistentEdges.empty(); }

    /** Closed boundary loops (for a manifold boundary; each boundary edge in exactly one loop). */
    std::size_t boundaryLoopCount() const { return m_boundaryLoopCount; }

    /** Edge-connected components; triangle t belongs to triangleComponent()[t]. Degenerate
     *  triangles form components of their own. */
    std::size_t componentCount() const { return m_componentCount; }
    const std::vector<std::uint32_t>& triangleComponent() const { return m_triangleComponent; }

    /** V - E + F over used points, edges and non-degenerate triangles (2 for a sphere, 0 for a
     * torus). */
    long long eulerCharacteristic() const;

private:
    std::vector<std::uint32_t> m_vertexPoint;
    std::vector<glm::vec3> m_pointPosition;
    std::vector<std::uint32_t> m_trianglePoints;
    std::vector<Edge> m_edges;
    std::vector<std::uint32_t> m_edgeTriangleOffset; // edgeCount + 1
    std::vector<std::uint32_t> m_edgeTriangles;
    std::vector<std::uint32_t> m_triangleEdges;
    std::vector<std::uint32_t>
        m_pointEdgeOffset; // CSR over low point: edges with a == p are [off[p], off[p+1])
    std::vector<std::uint32_t> m_boundaryEdges;
    std::vector<std::uint32_t> m_nonManifoldEdges;
    std::vector<std::uint32_t> m_nonManifoldPoints;
    std::vector<std::uint32_t> m_degenerateTriangles;
    std::vector<std::uint32_t> m_inconsistentEdges;
    std::vector<std::uint32_t> m_triangleComponent;
    std::size_t m_componentCount = 0;
    std::size_t m_boundaryLoopCount = 0;
    std::size_t m_usedPointCount = 0;
    float m_maxAbsCoordinate = 0;
    double m_halfExtent = 0;
    VolumeSums m_volumeSums;
    bool m_everyVertexUsed = true;
};

} // namespace kage::geometry
