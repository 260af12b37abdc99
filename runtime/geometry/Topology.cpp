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

} // namespace

Topology Topology::build(const Mesh& mesh) {
    Topology t;
    const std::size_t vertexCount = mesh.positions.size();
    const std::size_t triangleCount = mesh.indices.size() / 3;

    // 1. Weld equal positions (open addressing over bit patterns).
    t.m_vertexPoint.resize(vertexCount);
    {
        std::size_t capacity = std::bit_ceil(std::max<std::size_t>(16, vertexCount * 2));
        std::vector<std::uint32_t> slots(capacity, kNone);
        t.m_pointPosition.reserve(vertexCount);
        const std::size_t mask = capacity - 1;
        for (std::size_t v = 0; v < vertexCount; ++v) {
            PositionBits b = bitsOf(mesh.positions[v]);
            std::size_t slot = hashBits(b) & mask;
            while (true) {
                std::uint32_t p = slots[slot];
                if (p == kNone) {
                    p = static_cast<std::uint32_t>(t.m_pointPosition.size());
                    slots[slot] = p;
                    t.m_pointPosition.push_back(mesh.positions[v]);
                    t.m_vertexPoint[v] = p;
                    break;
                }
                if (bitsOf(t.m_pointPosition[p]) == b) {
                    t.m_vertexPoint[v] = p;
                    break;
                }
                slot = (slot + 1) & mask;
            }
        }
    }
    const std::size_t pointCount = t.m_pointPosition.size();
    glm::vec3 lo(std::numeric_limits<float>::infinity()),
        hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& q : t.m_pointPosition) {
        const float a = std::max({std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)});
        t.m_maxAbsCoordinate = a > t.m_maxAbsCoordinate ? a : t.m_maxAbsCoordinate; // NaN ignored
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    }
    const glm::dvec3 reference =
        pointCount ? 0.5 * (glm::dvec3(lo) + glm::dvec3(hi)) : glm::dvec3(0.0);
    t.m_volumeSums.reference = reference;

    // Triangle points; indices out of range make a triangle degenerate rather than crash.
    t.m_trianglePoints.resize(triangleCount * 3);
    std::vector<char> degenerate(triangleCount, 0);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        std::uint32_t p[3];
        bool bad = false;
        for (int k = 0; k < 3; ++k) {
            std::uint32_t v = mesh.indices[3 * f + k];
            if (v >= vertexCount) {
                bad = true;
                p[k] = kNone;
            } else {
                p[k] = t.m_vertexPoint[v];
            }
            t.m_trianglePoints[3 * f + k] = p[k];
        }
        if (bad || p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
            degenerate[f] = 1;
            t.m_degenerateTriangles.push_back(static_cast<std::uint32_t>(f));
            continue;
        }
        const glm::dvec3 a = glm::dvec3(t.m_pointPosition[p[0]]) - reference;
        const glm::dvec3 b = glm::dvec3(t.m_pointPosition[p[1]]) - reference;
        const glm::dvec3 c = glm::dvec3(t.m_pointPosition[p[2]]) - reference;
        const double v6 = glm::dot(a, glm::cross(b, c));
        t.m_volumeSums.volume6 += v6;
        t.m_volumeSums.moment += v6 * (a + b + c);
    }

    {
        std::vector<char> used(vertexCount, 0);
        for (std::size_t f = 0; f < triangleCount; ++f)
            if (!degenerate[f])
                for (int k = 0; k < 3; ++k)
                    used[mesh.indices[3 * f + k]] = 1;
        t.m_everyVertexUsed = std::find(used.begin(), used.end(), 0) == used.end();
    }

    // 2. Bucket triangle sides by their low point (counting sort), then group equal high points.
    std::vector<std::uint32_t> bucketStart(pointCount + 1, 0);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        if (degenerate[f]) continue;
        const std::uint32_t* p = &t.m_trianglePoints[3 * f];
        bucketStart[std::min(p[0], p[1]) + 1]++;
        bucketStart[std::min(p[1], p[2]) + 1]++;
        bucketStart[std::min(p[2], p[0]) + 1]++;
    }
    for (std::size_t i = 0; i < pointCount; ++i)
        bucketStart[i + 1] += bucketStart[i];
    std::vector<SideEntry> sides(bucketStart[pointCount]);
    {
        std::vector<std::uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
        for (std::size_t f = 0; f < triangleCount; ++f) {
            if (degenerate[f]) continue;
            const std::uint32_t* p = &t.m_trianglePoints[3 * f];
            for (int k = 0; k < 3; ++k) {
                std::uint32_t a = p[k], b = p[(k + 1) % 3];
                std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
                sides[fill[lo]++] = {hi, static_cast<std::uint32_t>(3 * f + k)};
            }
        }
    }

    t.m_triangleEdges.assign(triangleCount * 3, kNone);
    t.m_pointEdgeOffset.resize(pointCount + 1);
    t.m_edges.reserve(sides.size() / 2 + 1);
    t.m_edgeTriangleOffset.reserve(sides.size() / 2 + 2);
    t.m_edgeTriangles.reserve(sides.size());
    for (std::size_t lo = 0; lo < pointCount; ++lo) {
        t.m_pointEdgeOffset[lo] = static_cast<std::uint32_t>(t.m_edges.size());
        SideEntry* begin = sides.data() + bucketStart[lo];
        SideEntry* end = sides.data() + bucketStart[lo + 1];
        if (begin == end) continue;
        if (end - begin > 24) {
            std::sort(begin, end);
        } else {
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
        for (SideEntry* i = begin; i < end;) {
            std::uint32_t e = static_cast<std::uint32_t>(t.m_edges.size());
            t.m_edges.push_back({static_cast<std::uint32_t>(lo), i->high});
            t.m_edgeTriangleOffset.push_back(static_cast<std::uint32_t>(t.m_edgeTriangles.size()));
            std::uint32_t high = i->high;
            for (; i < end && i->high == high; ++i) {
                t.m_edgeTriangles.push_back(i->halfedge / 3);
                t.m_triangleEdges[i->halfedge] = e;
            }
        }
    }
    t.m_pointEdgeOffset[pointCount] = static_cast<std::uint32_t>(t.m_edges.size());
    t.m_edgeTriangleOffset.push_back(static_cast<std::uint32_t>(t.m_edgeTriangles.size()));

    // Edge classes and orientation. Halfedge h of edge e: the side of triangle edgeTriangles[i]
    // whose triangleEdges entry is e.
    auto sideOf = [&](std::uint32_t f, std::uint32_t e) -> std::uint32_t {
        for (int k = 0; k < 3; ++k)
            if (t.m_triangleEdges[3 * f + k] == e) return 3 * f + k;
        return kNone;
    };
    DisjointSets corners(triangleCount * 3);
    DisjointSets components(triangleCount);
    const std::size_t edgeCount = t.m_edges.size();
    for (std::uint32_t e = 0; e < edgeCount; ++e) {
        std::uint32_t begin = t.m_edgeTriangleOffset[e], end = t.m_edgeTriangleOffset[e + 1];
        std::uint32_t n = end - begin;
        for (std::uint32_t i = begin + 1; i < end; ++i)
            components.unite(t.m_edgeTriangles[begin], t.m_edgeTriangles[i]);
        if (n == 1) {
            t.m_boundaryEdges.push_back(e);
        } else if (n > 2) {
            t.m_nonManifoldEdges.push_back(e);
        } else {
            std::uint32_t f0 = t.m_edgeTriangles[begin], f1 = t.m_edgeTriangles[begin + 1];
            std::uint32_t h0 = sideOf(f0, e), h1 = sideOf(f1, e);
            std::uint32_t n0 = 3 * f0 + (h0 % 3 + 1) % 3, n1 = 3 * f1 + (h1 % 3 + 1) % 3;
            if (t.m_trianglePoints[h0] == t.m_trianglePoints[h1]) {
                t.m_inconsistentEdges.push_back(e);
                corners.unite(h0, h1);
                corners.unite(n0, n1);
            } else {
                corners.unite(h0, n1);
                corners.unite(n0, h1);
            }
        }
    }

    // 4. Fans per point.
    {
        std::vector<std::uint32_t> fans(pointCount, 0);
        std::vector<char> seen(triangleCount * 3, 0);
        for (std::size_t f = 0; f < triangleCount; ++f) {
            if (degenerate[f]) continue;
            for (int k = 0; k < 3; ++k) {
                std::uint32_t root = corners.find(static_cast<std::uint32_t>(3 * f + k));
                if (!seen[root]) {
                    seen[root] = 1;
                    fans[t.m_trianglePoints[3 * f + k]]++;
                }
            }
        }
        for (std::uint32_t p = 0; p < pointCount; ++p) {
            if (fans[p] > 0) t.m_usedPointCount++;
            if (fans[p] > 1) t.m_nonManifoldPoints.push_back(p);
        }
    }

    // 5. Components, numbered in order of their first triangle.
    t.m_triangleComponent.assign(triangleCount, kNone);
    {
        std::vector<std::uint32_t> label(triangleCount, kNone);
        for (std::uint32_t f = 0; f < triangleCount; ++f) {
            std::uint32_t root = components.find(f);
            if (label[root] == kNone)
                label[root] = static_cast<std::uint32_t>(t.m_componentCount++);
            t.m_triangleComponent[f] = label[root];
        }
    }

    // Boundary loops: connected groups of boundary edges.
    if (!t.m_boundaryEdges.empty()) {
        DisjointSets loops(pointCount);
        for (std::uint32_t e : t.m_boundaryEdges)
            loops.unite(t.m_edges[e].a, t.m_edges[e].b);
        std::vector<char> seen(pointCount, 0);
        for (std::uint32_t e : t.m_boundaryEdges) {
            std::uint32_t root = loops.find(t.m_edges[e].a);
            if (!seen[root]) {
                seen[root] = 1;
                t.m_boundaryLoopCount++;
            }
        }
    }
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
