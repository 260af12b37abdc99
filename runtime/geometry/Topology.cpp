#include "runtime/geometry/Topology.h"

#include "runtime/geometry/DisjointSets.h"

#include "runtime/geometry/Mesh.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace kage::geometry {

namespace {

constexpr std::uint32_t kNone = Topology::kNone;

struct PositionBits {
    std::uint32_t x, y, z;
    bool operator==(const PositionBits&) const = default;
};

PositionBits bitsOf(const glm::vec3& p) {
    PositionBits b;
    std::memcpy(&b.x, &p.x, 4);
    std::memcpy(&b.y, &p.y, 4);
    std::memcpy(&b.z, &p.z, 4);
    // -0 welds with +0: they are the same place.
    if (b.x == 0x80000000u) b.x = 0;
    if (b.y == 0x80000000u) b.y = 0;
    if (b.z == 0x80000000u) b.z = 0;
    return b;
}

std::uint64_t hashBits(const PositionBits& b) {
    std::uint64_t h = (std::uint64_t(b.x) * 0x9E3779B97F4A7C15ull) ^
                      (std::uint64_t(b.y) * 0xC2B2AE3D27D4EB4Full) ^
                      (std::uint64_t(b.z) * 0x165667B19E3779F9ull);
    return h ^ (h >> 29);
}

struct SideEntry {
    std::uint32_t high;
    std::uint32_t halfedge; // 3 * triangle + side
    bool operator<(const SideEntry& o) const {
        return high != o.high ? high < o.high : halfedge < o.halfedge;
    }
};

using Ids = std::vector<std::uint32_t>; // point, edge, triangle or halfedge ids

/** 1. Welds equal positions (open addressing over bit patterns): each vertex's point id, points
 *  numbered in first-use order, each at its first vertex's position. */
void weldPoints(const std::vector<glm::vec3>& positions, Ids& vertexPoint,
                std::vector<glm::vec3>& pointPosition) {
    const std::size_t vertexCount = positions.size();
    vertexPoint.resize(vertexCount);
    std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, vertexCount * 2));
    std::vector<std::uint32_t> slots(capacity, kNone);
    pointPosition.reserve(vertexCount);
    const std::size_t mask = capacity - 1;
    for (std::size_t v = 0; v < vertexCount; ++v) {
        PositionBits b = bitsOf(positions[v]);
        std::size_t slot = hashBits(b) & mask;
        while (true) {
            std::uint32_t p = slots[slot];
            if (p == kNone) {
                p = static_cast<std::uint32_t>(pointPosition.size());
                slots[slot] = p;
                pointPosition.push_back(positions[v]);
                vertexPoint[v] = p;
                break;
            }
            if (bitsOf(pointPosition[p]) == b) {
                vertexPoint[v] = p;
                break;
            }
            slot = (slot + 1) & mask;
        }
    }
}

/** The centre of the points' bounds (the volume sums' reference; the origin without points),
 *  in `maxAbsCoordinate` their largest absolute coordinate, NaN ignored, and in `halfExtent`
 *  half the bounds' largest side. */
glm::dvec3 measurePoints(const std::vector<glm::vec3>& points, float& maxAbsCoordinate,
                         double& halfExtent) {
    glm::vec3 lo(std::numeric_limits<float>::infinity()),
        hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& q : points) {
        const float a = std::max({std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)});
        maxAbsCoordinate = a > maxAbsCoordinate ? a : maxAbsCoordinate; // NaN ignored
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    if (points.empty()) return glm::dvec3(0.0);
    const glm::dvec3 size = glm::dvec3(hi) - glm::dvec3(lo);
    const double largest = std::max({size.x, size.y, size.z});
    halfExtent = std::isfinite(largest) ? 0.5 * largest : 0.0;
    return 0.5 * (glm::dvec3(lo) + glm::dvec3(hi));
}

/**
 * Each triangle's three point ids; indices out of range make a triangle degenerate rather than
 * crash (its id there is kNone). Degenerate triangles are flagged in `degenerate` and listed in
 * `degenerateTriangles`; the others add to `sums` (relative to sums.reference, already set).
 */
void resolveTriangles(const Ids& indices, const Ids& vertexPoint,
                      const std::vector<glm::vec3>& pointPosition, Ids& trianglePoints,
                      std::vector<char>& degenerate, Ids& degenerateTriangles,
                      Topology::VolumeSums& sums) {
    const std::size_t vertexCount = vertexPoint.size();
    const std::size_t triangleCount = indices.size() / 3;
    const glm::dvec3 reference = sums.reference;
    trianglePoints.resize(triangleCount * 3);
    degenerate.assign(triangleCount, 0);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        std::uint32_t p[3];
        bool bad = false;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t v = indices[3 * f + k];
            if (v >= vertexCount) {
                bad = true;
                p[k] = kNone;
            } else {
                p[k] = vertexPoint[v];
            }
            trianglePoints[3 * f + k] = p[k];
        }
        if (bad || p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
            degenerate[f] = 1;
            degenerateTriangles.push_back(static_cast<std::uint32_t>(f));
            continue;
        }
        const glm::dvec3 a = glm::dvec3(pointPosition[p[0]]) - reference;
        const glm::dvec3 b = glm::dvec3(pointPosition[p[1]]) - reference;
        const glm::dvec3 c = glm::dvec3(pointPosition[p[2]]) - reference;
        const double v6 = glm::dot(a, glm::cross(b, c));
        sums.volume6 += v6;
        sums.moment += v6 * (a + b + c);
    }
}

/** Every vertex is a corner of a non-degenerate triangle. */
bool allVerticesUsed(const Ids& indices, std::size_t vertexCount,
                     const std::vector<char>& degenerate) {
    const std::size_t triangleCount = indices.size() / 3;
    std::vector<char> used(vertexCount, 0);
    for (std::size_t f = 0; f < triangleCount; ++f)
        if (!degenerate[f])
            for (int k = 0; k < 3; ++k)
                used[indices[3 * f + k]] = 1;
    return std::find(used.begin(), used.end(), 0) == used.end();
}

/**
 * 2a. The sides of the non-degenerate triangles bucketed by their low point (counting sort):
 * the sides whose low point is p are [bucketStart[p], bucketStart[p + 1]), in triangle order.
 */
std::vector<SideEntry> bucketSides(const Ids& trianglePoints, const std::vector<char>& degenerate,
                                   std::size_t pointCount, Ids& bucketStart) {
    const std::size_t triangleCount = degenerate.size();
    bucketStart.assign(pointCount + 1, 0);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        if (degenerate[f]) continue;
        const std::uint32_t* p = &trianglePoints[3 * f];
        bucketStart[std::min(p[0], p[1]) + 1]++;
        bucketStart[std::min(p[1], p[2]) + 1]++;
        bucketStart[std::min(p[2], p[0]) + 1]++;
    }
    for (std::size_t i = 0; i < pointCount; ++i)
        bucketStart[i + 1] += bucketStart[i];
    std::vector<SideEntry> sides(bucketStart[pointCount]);
    std::vector<std::uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        if (degenerate[f]) continue;
        const std::uint32_t* p = &trianglePoints[3 * f];
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = p[k], b = p[(k + 1) % 3];
            std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
            sides[fill[lo]++] = {hi, static_cast<std::uint32_t>(3 * f + k)};
        }
    }
    return sides;
}

/** Sorts one bucket by (high point, halfedge): insertion sort for the usual short bucket. */
void sortBucket(SideEntry* begin, SideEntry* end) {
    if (end - begin > 24) {
        std::sort(begin, end);
        return;
    }
    for (SideEntry* i = begin + 1; i < end; ++i) {
        SideEntry x = *i;
        SideEntry* j = i;
        while (j > begin && x < *(j - 1)) {
            *j = *(j - 1);
            --j;
        }
        *j = x;
    }
}

/** The edge table's arrays, as Topology stores them (references into the one being built). */
struct EdgeTable {
    std::vector<Topology::Edge>& edges;
    Ids& edgeTriangleOffset;
    Ids& edgeTriangles;
    Ids& triangleEdges;
    Ids& pointEdgeOffset;
};

/**
 * 2b, 3. Groups each bucket's sides by high point into edges, sorted by (low, high): each edge's
 * triangles (in triangle order), each triangle side's edge, and the CSR over low points.
 */
void buildEdges(std::vector<SideEntry>& sides, const Ids& bucketStart, std::size_t triangleCount,
                const EdgeTable& out) {
    const std::size_t pointCount = bucketStart.size() - 1;
    out.triangleEdges.assign(triangleCount * 3, kNone);
    out.pointEdgeOffset.resize(pointCount + 1);
    out.edges.reserve(sides.size() / 2 + 1);
    out.edgeTriangleOffset.reserve(sides.size() / 2 + 2);
    out.edgeTriangles.reserve(sides.size());
    for (std::size_t lo = 0; lo < pointCount; ++lo) {
        out.pointEdgeOffset[lo] = static_cast<std::uint32_t>(out.edges.size());
        SideEntry* begin = sides.data() + bucketStart[lo];
        SideEntry* end = sides.data() + bucketStart[lo + 1];
        if (begin == end) continue;
        sortBucket(begin, end);
        for (SideEntry* i = begin; i < end;) {
            std::uint32_t e = static_cast<std::uint32_t>(out.edges.size());
            out.edges.push_back({static_cast<std::uint32_t>(lo), i->high});
            out.edgeTriangleOffset.push_back(static_cast<std::uint32_t>(out.edgeTriangles.size()));
            std::uint32_t high = i->high;
            for (; i < end && i->high == high; ++i) {
                out.edgeTriangles.push_back(i->halfedge / 3);
                out.triangleEdges[i->halfedge] = e;
            }
        }
    }
    out.pointEdgeOffset[pointCount] = static_cast<std::uint32_t>(out.edges.size());
    out.edgeTriangleOffset.push_back(static_cast<std::uint32_t>(out.edgeTriangles.size()));
}

/** The halfedge (3 * triangle + side) of triangle f that lies on edge e, or kNone. */
std::uint32_t sideOf(const Ids& triangleEdges, std::uint32_t f, std::uint32_t e) {
    for (int k = 0; k < 3; ++k)
        if (triangleEdges[3 * f + k] == e) return 3 * f + k;
    return kNone;
}

/** What classifyEdges finds: the problem lists (ascending) and the unions it makes. */
struct EdgeClasses {
    Ids& boundaryEdges;
    Ids& nonManifoldEdges;
    Ids& inconsistentEdges;
    DisjointSets& corners;    // corners around a point joined across 2-triangle edges
    DisjointSets& components; // triangles joined across shared edges
};

/**
 * Edge classes and orientation: 1 triangle a boundary edge, 3+ non-manifold, 2 a manifold edge,
 * whose two halfedges' corners are joined into fans (and which is inconsistent when both
 * triangles run it the same way). Every edge joins its triangles into one component.
 */
void classifyEdges(const Ids& edgeTriangleOffset, const Ids& edgeTriangles,
                   const Ids& triangleEdges, const Ids& trianglePoints, const EdgeClasses& out) {
    const std::size_t edgeCount = edgeTriangleOffset.size() - 1;
    for (std::uint32_t e = 0; e < edgeCount; ++e) {
        std::uint32_t begin = edgeTriangleOffset[e], end = edgeTriangleOffset[e + 1];
        std::uint32_t n = end - begin;
        for (std::uint32_t i = begin + 1; i < end; ++i)
            out.components.unite(edgeTriangles[begin], edgeTriangles[i]);
        if (n == 1) {
            out.boundaryEdges.push_back(e);
        } else if (n > 2) {
            out.nonManifoldEdges.push_back(e);
        } else {
            std::uint32_t f0 = edgeTriangles[begin], f1 = edgeTriangles[begin + 1];
            std::uint32_t h0 = sideOf(triangleEdges, f0, e), h1 = sideOf(triangleEdges, f1, e);
            std::uint32_t n0 = 3 * f0 + (h0 % 3 + 1) % 3, n1 = 3 * f1 + (h1 % 3 + 1) % 3;
            if (trianglePoints[h0] == trianglePoints[h1]) {
                out.inconsistentEdges.push_back(e);
                out.corners.unite(h0, h1);
                out.corners.unite(n0, n1);
            } else {
                out.corners.unite(h0, n1);
                out.corners.unite(n0, h1);
            }
        }
    }
}

/**
 * 4. Fans per point: the corner sets around each point. Returns how many points have a fan
 * (the used points); points with more than one are listed in `nonManifoldPoints`.
 */
std::size_t countFans(const Ids& trianglePoints, const std::vector<char>& degenerate,
                      std::size_t pointCount, DisjointSets& corners, Ids& nonManifoldPoints) {
    const std::size_t triangleCount = degenerate.size();
    std::size_t usedPointCount = 0;
    std::vector<std::uint32_t> fans(pointCount, 0);
    std::vector<char> seen(triangleCount * 3, 0);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        if (degenerate[f]) continue;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t root = corners.find(static_cast<std::uint32_t>(3 * f + k));
            if (!seen[root]) {
                seen[root] = 1;
                fans[trianglePoints[3 * f + k]]++;
            }
        }
    }
    for (std::uint32_t p = 0; p < pointCount; ++p) {
        if (fans[p] > 0) usedPointCount++;
        if (fans[p] > 1) nonManifoldPoints.push_back(p);
    }
    return usedPointCount;
}

/** 5. Each triangle's component, numbered in order of their first triangle; returns the count. */
std::size_t labelComponents(std::size_t triangleCount, DisjointSets& components,
                            Ids& triangleComponent) {
    std::size_t componentCount = 0;
    triangleComponent.assign(triangleCount, kNone);
    std::vector<std::uint32_t> label(triangleCount, kNone);
    for (std::uint32_t f = 0; f < triangleCount; ++f) {
        std::uint32_t root = components.find(f);
        if (label[root] == kNone) label[root] = static_cast<std::uint32_t>(componentCount++);
        triangleComponent[f] = label[root];
    }
    return componentCount;
}

/** Boundary loops: connected groups of boundary edges. */
std::size_t countBoundaryLoops(const std::vector<Topology::Edge>& edges, const Ids& boundaryEdges,
                               std::size_t pointCount) {
    if (boundaryEdges.empty()) return 0;
    std::size_t loopCount = 0;
    DisjointSets loops(pointCount);
    for (std::uint32_t e : boundaryEdges)
        loops.unite(edges[e].a, edges[e].b);
    std::vector<char> seen(pointCount, 0);
    for (std::uint32_t e : boundaryEdges) {
        std::uint32_t root = loops.find(edges[e].a);
        if (!seen[root]) {
            seen[root] = 1;
            loopCount++;
        }
    }
    return loopCount;
}

} // namespace

// The stages listed in Topology.h, in order; each reads only what the ones before it filled.
Topology Topology::build(const Mesh& mesh) {
    Topology t;
    const std::size_t triangleCount = mesh.indices.size() / 3;

    weldPoints(mesh.positions, t.m_vertexPoint, t.m_pointPosition);
    const std::size_t pointCount = t.m_pointPosition.size();
    t.m_volumeSums.reference =
        measurePoints(t.m_pointPosition, t.m_maxAbsCoordinate, t.m_halfExtent);
    std::vector<char> degenerate;
    resolveTriangles(mesh.indices, t.m_vertexPoint, t.m_pointPosition, t.m_trianglePoints,
                     degenerate, t.m_degenerateTriangles, t.m_volumeSums);
    t.m_everyVertexUsed = allVerticesUsed(mesh.indices, mesh.positions.size(), degenerate);

    std::vector<std::uint32_t> bucketStart;
    std::vector<SideEntry> sides =
        bucketSides(t.m_trianglePoints, degenerate, pointCount, bucketStart);
    buildEdges(sides, bucketStart, triangleCount,
               {t.m_edges, t.m_edgeTriangleOffset, t.m_edgeTriangles, t.m_triangleEdges,
                t.m_pointEdgeOffset});

    DisjointSets corners(triangleCount * 3);
    DisjointSets components(triangleCount);
    classifyEdges(
        t.m_edgeTriangleOffset, t.m_edgeTriangles, t.m_triangleEdges, t.m_trianglePoints,
        {t.m_boundaryEdges, t.m_nonManifoldEdges, t.m_inconsistentEdges, corners, components});
    t.m_usedPointCount =
        countFans(t.m_trianglePoints, degenerate, pointCount, corners, t.m_nonManifoldPoints);
    t.m_componentCount = labelComponents(triangleCount, components, t.m_triangleComponent);
    t.m_boundaryLoopCount = countBoundaryLoops(t.m_edges, t.m_boundaryEdges, pointCount);
    return t;
}

std::uint32_t Topology::oppositeTriangle(std::uint32_t e, std::uint32_t f) const {
    if (edgeTriangleCount(e) != 2) return kNone;
    std::uint32_t f0 = m_edgeTriangles[m_edgeTriangleOffset[e]],
                  f1 = m_edgeTriangles[m_edgeTriangleOffset[e] + 1];
    if (f == f0) return f1;
    if (f == f1) return f0;
    return kNone;
}

std::uint32_t Topology::findEdge(std::uint32_t p, std::uint32_t q) const {
    std::uint32_t lo = std::min(p, q), hi = std::max(p, q);
    if (hi >= pointCount()) return kNone;
    auto begin = m_edges.begin() + m_pointEdgeOffset[lo],
         end = m_edges.begin() + m_pointEdgeOffset[lo + 1];
    auto it = std::lower_bound(begin, end, hi,
                               [](const Edge& edge, std::uint32_t b) { return edge.b < b; });
    return (it != end && it->b == hi) ? static_cast<std::uint32_t>(it - m_edges.begin()) : kNone;
}

long long Topology::eulerCharacteristic() const {
    return static_cast<long long>(m_usedPointCount) - static_cast<long long>(m_edges.size()) +
           static_cast<long long>(triangleCount() - m_degenerateTriangles.size());
}

} // namespace kage::geometry
