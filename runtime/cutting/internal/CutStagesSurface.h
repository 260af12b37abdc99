#pragma once

// Internal to kage_cutting (included by PlaneCutter.cpp only): stages 0-5 of a cut job, from the
// input checks to the cap (see CutJob).

#include "runtime/cutting/internal/CutJob.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace kage::cutting::detail {

// 0. Input checks (cheap ones only: this runs inside a frame).
inline bool CutJob::checkInput() {
    vertexCount = mesh.positions.size();
    triangleCount = mesh.triangleCount();
    if (triangleCount == 0) return fail("the mesh has no triangles");
    if (mesh.indices.size() % 3 != 0) return fail("index count is not a multiple of 3");
    for (std::size_t size :
         {mesh.normals.size(), mesh.tangents.size(), mesh.uv0.size(), mesh.uv1.size(),
          mesh.colors.size(), mesh.skinWeights.size(), mesh.skinJoints.size()})
        if (size != 0 && size != vertexCount)
            return fail("a vertex attribute array does not match the vertex count");
    if (mesh.triangleSubmesh.size() != triangleCount)
        return fail("triangleSubmesh does not match the triangle count");
    // Vertex and submesh indices are checked where the passes below read them (every
    // triangle's are read once), or all at once where the plane misses.
    if (topology.triangleCount() != triangleCount || topology.vertexPoint().size() != vertexCount)
        return fail("the topology was built for another mesh");
    {
        // Positions are 32-bit floats: far from the origin they are coarse for a small mesh.
        // The cut is exact to within that spacing (in the mesh's local frame, in double) while
        // it is at most 1/128 of the mesh's size; past that it is refused.
        const float far = topology.maxAbsCoordinate();
        const double spacing =
            double(std::nextafter(far, std::numeric_limits<float>::infinity())) - double(far);
        const double size = 2.0 * topology.halfExtent();
        if (spacing > size * 0x1p-7) {
            std::ostringstream message;
            message << "the mesh is too far from the origin for its size to be cut: its 32-bit "
                       "positions near "
                    << far << " are " << spacing << " apart, more than 1/128 of its size " << size
                    << "; move it nearer the origin (its local frame)";
            return fail(message.str());
        }
    }
    s.prepareLookups(topology.edgeCount(), topology.pointCount(), triangleCount);
    if (!topology.nonManifoldEdges().empty()) {
        std::uint32_t e = topology.nonManifoldEdges().front();
        auto tris = topology.edgeTriangles(e);
        std::string list;
        for (std::size_t i = 0; i < tris.size() && i < 4; ++i)
            list += (i ? ", " : "") + std::to_string(tris[i]);
        if (tris.size() > 4) list += ", ...";
        return fail("non-manifold edge " + formatPoint(topology.pointPosition(topology.edge(e).a)) +
                    " - " + formatPoint(topology.pointPosition(topology.edge(e).b)) +
                    " is shared by " + std::to_string(tris.size()) + " triangles (" + list + "); " +
                    std::to_string(topology.nonManifoldEdges().size()) +
                    " non-manifold edge(s) in all");
    }
    double normalLength = glm::length(plane.normal);
    if (!(normalLength > 0) || !std::isfinite(normalLength) || !std::isfinite(plane.point.x) ||
        !std::isfinite(plane.point.y) || !std::isfinite(plane.point.z))
        return fail("the cut plane needs a finite point and a non-zero normal");
    n = plane.normal / normalLength;
    offset = glm::dot(n, plane.point);
    result.inputClosed = topology.isClosed();
    if (!topology.isConsistentlyOriented()) {
        // Pieces holding a flipped triangle are not solids: their closedness is checked on the
        // finished meshes (verifyPieces).
        verifyPieces = true;
        const std::uint32_t e = topology.inconsistentEdges().front();
        auto tris = topology.edgeTriangles(e);
        result.warnings.push_back(
            "the mesh is not consistently oriented: triangles " + std::to_string(tris[0]) +
            " and " + std::to_string(tris[1]) + " run their shared edge " +
            formatPoint(topology.pointPosition(topology.edge(e).a)) + " - " +
            formatPoint(topology.pointPosition(topology.edge(e).b)) + " the same way (" +
            std::to_string(topology.inconsistentEdges().size()) +
            " such edge(s)); pieces holding a flipped triangle are reported open");
    }
    return true;
}

inline std::optional<std::string> CutJob::checkTriangle(std::size_t t) const {
    for (int k = 0; k < 3; ++k)
        if (mesh.indices[3 * t + k] >= vertexCount)
            return "a triangle refers to vertex " + std::to_string(mesh.indices[3 * t + k]) +
                   " of " + std::to_string(vertexCount);
    if (mesh.triangleSubmesh[t] >= mesh.submeshes.size())
        return std::string("a triangle refers to a missing submesh");
    return std::nullopt;
}

inline std::optional<std::string> CutJob::checkAllTriangles() const {
    if (maxOf(mesh.indices) < vertexCount && maxOf(mesh.triangleSubmesh) < mesh.submeshes.size())
        return std::nullopt;
    for (std::size_t t = 0; t < triangleCount; ++t)
        if (auto problem = checkTriangle(t)) return problem;
    return std::nullopt;
}

inline bool CutJob::wholeMesh() {
    if (auto problem = checkAllTriangles()) return fail(*problem);
    CutPiece piece;
    piece.mesh = mesh;
    piece.side = above > 0 ? CutSide::Above : CutSide::Below;
    piece.closed = result.inputClosed && topology.isConsistentlyOriented();
    finishPieceProperties(piece, topology.volumeSums().reference);
    piece.mass = options.mass;
    piece.holdsFixedPoint = options.fixedPoint.has_value();
    piece.bounds = geometry::computeBounds(mesh);
    result.cut = false;
    result.pieces.clear();
    result.pieces.push_back(std::move(piece));
    return false;
}

// 1. Side of every welded point (its signed distance is recomputed where a cut needs it, by the
//    same formula, rather than stored for every point).
inline bool CutJob::classifyPoints() {
    pointCount = topology.pointCount();
    s.side.resize(pointCount);
    maxAbs = topology.maxAbsCoordinate();
    tolerance = options.onPlaneTolerance >= 0 ? options.onPlaneTolerance : defaultTolerance();
    pointPositions = pointCount ? &topology.pointPosition(0) : nullptr;
    std::size_t snapped = 0;
    {
        const glm::vec3* positions = pointPositions;
        const std::size_t count = pointCount;
        const glm::dvec3 normal = n;
        const double d0 = offset, tol = tolerance;
        std::size_t nAbove = 0, nBelow = 0;
        bool finite = true;
        std::int8_t* side = s.side.data();
        for (std::size_t p = 0; p < count; ++p) {
            const glm::vec3& q = positions[p];
            const double d =
                normal.x * double(q.x) + normal.y * double(q.y) + normal.z * double(q.z) - d0;
            const int isAbove = d > tol, isBelow = d < -tol;
            side[p] = static_cast<std::int8_t>(isAbove - isBelow);
            nAbove += isAbove;
            nBelow += isBelow;
            snapped += (isAbove | isBelow | (d == 0)) ^ 1;
            finite &= d - d == 0; // false for inf and NaN
        }
        above = nAbove;
        below = nBelow;
        if (!finite)
            for (std::uint32_t p = 0; p < count; ++p)
                if (!std::isfinite(distanceOf(p)))
                    return fail("vertex position " + formatPoint(pointPositions[p]) +
                                " is not finite");
        // Points an earlier attempt found an edge crossing to round onto (weldCrossing): on the
        // plane as far as floats can tell.
        for (std::uint32_t p : s.forcedOnPlane) {
            if (side[p] == 0) continue;
            (side[p] > 0 ? above : below)--;
            side[p] = 0;
            ++snapped;
        }
        on = count - above - below;
    }
    result.snappedPoints = static_cast<std::uint32_t>(snapped);
    if (on == 0 && (above == 0 || below == 0)) return wholeMesh();
    return true;
}

// 2. Triangles wholly on one side with no corner on the plane take the fast path: their points
//    join one component. The rest ("special") are resolved below.
inline bool CutJob::classifyTriangles() {
    s.sets.reset(pointCount);
    s.triangleCode.resize(triangleCount);
    s.special.clear();
    // Triangles with a vertex index out of range are among the topology's degenerate ones (with
    // a point id kNone): refuse them before reading anything by those ids.
    for (std::uint32_t t : topology.degenerateTriangles())
        if (auto problem = checkTriangle(t)) return fail(*problem);
    trianglePoints = topology.trianglePointIds().data();
    const std::uint32_t* const points = trianglePoints;
    const std::size_t count = triangleCount;
    geometry::DisjointSets& sets = s.sets;
    std::vector<std::uint32_t>& special = s.special;
    std::size_t fast[2] = {0, 0}; // below, above
    const std::int8_t* side = s.side.data();
    std::uint8_t* code = s.triangleCode.data();
    std::uint32_t* parent = sets.parent.data();
    for (std::size_t t = 0; t < count; ++t) {
        const std::uint32_t px = points[3 * t], py = points[3 * t + 1], pz = points[3 * t + 2];
        if (px == py || py == pz || pz == px) {
            code[t] = kSkip;
            continue;
        }
        const int c0 = side[px], c1 = side[py], c2 = side[pz];
        if (c0 != 0 && c0 == c1 && c0 == c2) {
            code[t] = c0 > 0 ? kAbove : kBelow;
            ++fast[c0 > 0];
            // Usually all three corners already hang off one root.
            const std::uint32_t q = parent[px];
            if (q == parent[py] && q == parent[pz] && parent[q] == q) continue;
            std::uint32_t rx = sets.find(px), ry = sets.find(py), rz = sets.find(pz);
            if (rx != ry || rx != rz) {
                std::uint32_t r = std::min({rx, ry, rz}); // the smallest id roots: deterministic
                sets.parent[rx] = r;
                sets.parent[ry] = r;
                sets.parent[rz] = r;
            }
        } else {
            code[t] = kSpecial;
            special.push_back(static_cast<std::uint32_t>(t));
        }
    }
    fastTriangles[0] = fast[0];
    fastTriangles[1] = fast[1];
    return true;
}

inline std::uint32_t CutJob::cutPointOfPoint(std::uint32_t point, std::uint32_t vertex) {
    std::uint32_t& id = s.pointCut[point];
    if (id == kNone) {
        id = static_cast<std::uint32_t>(s.cutPoints.size());
        CutPoint c;
        c.pointA = point;
        c.position = topology.pointPosition(point);
        c.vertexA = c.vertexB = vertex;
        s.cutPoints.push_back(c);
    }
    return id;
}

// The crossing of the edge between points p and q; positions depend only on the points (in id
// order), so both triangles of the edge get bit-identical positions.
inline std::uint32_t CutJob::cutPointOfEdge(std::uint32_t p, std::uint32_t q, std::uint32_t vp,
                                            std::uint32_t vq, std::uint32_t edge) {
    if (p > q) {
        std::swap(p, q);
        std::swap(vp, vq);
    }
    std::uint32_t& id = s.edgeCut[edge];
    if (id == kNone) {
        id = static_cast<std::uint32_t>(s.cutPoints.size());
        CutPoint c;
        c.pointA = p;
        c.pointB = q;
        c.edge = edge;
        const double dp = distanceOf(p), dq = distanceOf(q);
        c.t = dp / (dp - dq);
        glm::dvec3 a(topology.pointPosition(p)), b(topology.pointPosition(q));
        c.position = glm::vec3(a + c.t * (b - a));
        // A crossing that rounds onto an end (a point a hair off the plane, far from the
        // origin where floats are coarse) would weld with it in the written piece: that end
        // is on the plane, and the cut is redone with it there (PlaneCutter::cutAttempt).
        if (sameFloatPosition(c.position, topology.pointPosition(p))) s.crossedOnto.push_back(p);
        if (sameFloatPosition(c.position, topology.pointPosition(q))) s.crossedOnto.push_back(q);
        c.vertexA = vp;
        c.vertexB = vq;
        c.vertexT = static_cast<float>(c.t);
        s.cutPoints.push_back(c);
    }
    return id;
}

// 3. Special triangles: split the crossing ones, record cut points and segments.
inline bool CutJob::splitSpecialTriangles() {
    s.specialInfo.assign(s.special.size(), SpecialInfo{});
    s.subTriangles.clear();
    s.cutPoints.clear();
    s.segments.clear();
    planeNodes = 0;
    for (std::size_t i = 0; i < s.special.size(); ++i)
        s.triangleSpecial[s.special[i]] = static_cast<std::uint32_t>(i);

    for (std::size_t i = 0; i < s.special.size(); ++i) {
        const std::uint32_t t = s.special[i];
        if (auto problem = checkTriangle(t)) return fail(*problem);
        const glm::uvec3 pt = topology.trianglePoints(t);
        const glm::uvec3 vt = mesh.triangle(t);
        const std::uint32_t p[3] = {pt.x, pt.y, pt.z};
        const std::uint32_t v[3] = {vt.x, vt.y, vt.z};
        const int c[3] = {s.side[p[0]], s.side[p[1]], s.side[p[2]]};
        const bool hasAbove = c[0] > 0 || c[1] > 0 || c[2] > 0;
        const bool hasBelow = c[0] < 0 || c[1] < 0 || c[2] < 0;
        SpecialInfo& info = s.specialInfo[i];
        info.firstSub = static_cast<std::uint32_t>(s.subTriangles.size());

        if (!(hasAbove && hasBelow)) {
            // Not crossing: one side, decided by the strict corners, or by the normal for a face in
            // the plane.
            if (hasAbove)
                info.side = CutSide::Above;
            else if (hasBelow)
                info.side = CutSide::Below;
            else {
                glm::dvec3 fn =
                    normalOf(mesh.positions[v[0]], mesh.positions[v[1]], mesh.positions[v[2]]);
                info.side = glm::dot(fn, n) < 0 ? CutSide::Above : CutSide::Below;
            }
            std::uint32_t rep = kNone;
            for (int k = 0; k < 3; ++k)
                if (c[k] != 0) {
                    if (rep == kNone)
                        rep = p[k];
                    else
                        s.sets.unite(rep, p[k]);
                }
            if (rep == kNone) rep = static_cast<std::uint32_t>(pointCount) + planeNodes++;
            info.rep = rep;
            SubTriangle sub;
            sub.triangle = t;
            sub.rep = rep;
            sub.side = info.side;
            for (int k = 0; k < 3; ++k)
                sub.corners[k] = plainCorner(v[k]);
            s.subTriangles.push_back(sub);
            info.subCount = 1;
            continue;
        }

        info.split = true;
        int onCorner = -1;
        for (int k = 0; k < 3; ++k)
            if (c[k] == 0) onCorner = k;
        if (onCorner >= 0) {
            splitThroughCorner(t, p, v, c, onCorner);
            info.subCount = 2;
        } else {
            splitAcross(t, p, v, c);
            info.subCount = 3;
        }
    }
    s.sets.grow(pointCount + planeNodes);
    return true;
}

inline CutSide sideOfClass(int cls) {
    return cls > 0 ? CutSide::Above : CutSide::Below;
}

// (on, x, -x): A on the plane, B and C on opposite sides; X where BC crosses.
inline void CutJob::splitThroughCorner(std::uint32_t t, const std::uint32_t p[3],
                                       const std::uint32_t v[3], const int c[3], int onCorner) {
    const int a = onCorner, b = (a + 1) % 3, cc = (a + 2) % 3;
    std::uint32_t x = cutPointOfEdge(p[b], p[cc], v[b], v[cc], topology.triangleEdge(t, b));
    std::uint32_t aCut = cutPointOfPoint(p[a], v[a]);
    Corner cx = edgeCorner(x, p[b], v[b], v[cc]);
    SubTriangle s1{t, p[b], sideOfClass(c[b]), {plainCorner(v[a]), plainCorner(v[b]), cx}};
    SubTriangle s2{t, p[cc], sideOfClass(c[cc]), {plainCorner(v[a]), cx, plainCorner(v[cc])}};
    s.subTriangles.push_back(s1);
    s.subTriangles.push_back(s2);
    // The cap runs against the piece below: (A, B, X) below runs X -> A, (A, X, C) below runs
    // A -> X.
    if (c[b] < 0)
        s.segments.push_back({aCut, x, p[b], p[cc], t});
    else
        s.segments.push_back({x, aCut, p[cc], p[b], t});
}

// A alone on its side; X on AB, Y on CA; the quad X B C Y on the other side.
inline void CutJob::splitAcross(std::uint32_t t, const std::uint32_t p[3], const std::uint32_t v[3],
                                const int c[3]) {
    int a = 0;
    for (int k = 0; k < 3; ++k)
        if (c[k] != c[(k + 1) % 3] && c[k] != c[(k + 2) % 3]) a = k;
    const int b = (a + 1) % 3, cc = (a + 2) % 3;
    std::uint32_t x = cutPointOfEdge(p[a], p[b], v[a], v[b], topology.triangleEdge(t, a));
    std::uint32_t y = cutPointOfEdge(p[cc], p[a], v[cc], v[a], topology.triangleEdge(t, cc));
    Corner cx = edgeCorner(x, p[a], v[a], v[b]);
    Corner cy = edgeCorner(y, p[a], v[a], v[cc]);
    s.sets.unite(p[b], p[cc]);
    const CutSide lone = sideOfClass(c[a]), other = sideOfClass(c[b]);
    s.subTriangles.push_back({t, p[a], lone, {plainCorner(v[a]), cx, cy}});
    // Split the quad along its shorter diagonal (deterministic, better shaped).
    glm::dvec3 px(s.cutPoints[x].position), py(s.cutPoints[y].position);
    glm::dvec3 pb(topology.pointPosition(p[b])), pc(topology.pointPosition(p[cc]));
    if (glm::dot(px - pc, px - pc) <= glm::dot(pb - py, pb - py)) {
        s.subTriangles.push_back({t, p[b], other, {cx, plainCorner(v[b]), plainCorner(v[cc])}});
        s.subTriangles.push_back({t, p[b], other, {cx, plainCorner(v[cc]), cy}});
    } else {
        s.subTriangles.push_back({t, p[b], other, {cx, plainCorner(v[b]), cy}});
        s.subTriangles.push_back({t, p[b], other, {cy, plainCorner(v[b]), plainCorner(v[cc])}});
    }
    // (A, X, Y) runs X -> Y, the quad Y -> X; the cap runs against the one below.
    if (c[a] < 0)
        s.segments.push_back({y, x, p[a], p[b], t});
    else
        s.segments.push_back({x, y, p[b], p[a], t});
}

// Edges with both ends on the plane: they join their two triangles when both are on one side,
// and are cut segments when the sides differ.
inline bool CutJob::joinOnPlaneEdges() {
    bool touchingEdge = false;
    for (std::size_t i = 0; i < s.special.size(); ++i) {
        const SpecialInfo& info = s.specialInfo[i];
        if (info.split) continue;
        const std::uint32_t t = s.special[i];
        const glm::uvec3 pt = topology.trianglePoints(t);
        const std::uint32_t p[3] = {pt.x, pt.y, pt.z};
        for (int k = 0; k < 3; ++k) {
            std::uint32_t p0 = p[k], p1 = p[(k + 1) % 3];
            if (s.side[p0] != 0 || s.side[p1] != 0) continue;
            std::uint32_t e = topology.triangleEdge(t, k);
            if (e == geometry::Topology::kNone || topology.edgeTriangleCount(e) != 2) continue;
            std::uint32_t other = topology.oppositeTriangle(e, t);
            if (other == geometry::Topology::kNone) continue;
            std::uint32_t j = s.triangleSpecial[other];
            if (j == kNone || s.specialInfo[j].split) continue;
            const SpecialInfo& otherInfo = s.specialInfo[j];
            if (otherInfo.side == info.side) {
                if (t < other) s.sets.unite(info.rep, otherInfo.rep);
                if (t < other && info.rep < pointCount && otherInfo.rep < pointCount &&
                    touchesConcaveEdge(other, p, k, info.side))
                    touchingEdge = true;
            } else if (info.side == CutSide::Below) {
                std::uint32_t a = cutPointOfPoint(p0, mesh.indices[3 * t + k]);
                std::uint32_t b = cutPointOfPoint(p1, mesh.indices[3 * t + (k + 1) % 3]);
                s.segments.push_back({b, a, info.rep, otherInfo.rep, t});
            }
        }
    }
    return touchingEdge;
}

// Both faces of the on-plane edge k of p (the points of a triangle) on one side with a corner off
// the plane: if the solid also fills the other side at this edge (a concave edge touching the
// plane), the pieces on this side would meet along the edge only. Such a plane is moved
// (PlaneCutter::cutAttempt).
inline bool CutJob::touchesConcaveEdge(std::uint32_t other, const std::uint32_t p[3], int k,
                                       CutSide side) const {
    const std::uint32_t p0 = p[k], p1 = p[(k + 1) % 3];
    const glm::uvec3 po = topology.trianglePoints(other);
    const std::uint32_t c1 = p[(k + 2) % 3];
    const std::uint32_t c2 =
        po.x != p0 && po.x != p1 ? po.x : (po.y != p0 && po.y != p1 ? po.y : po.z);
    const glm::dvec3 e0(topology.pointPosition(p0));
    const glm::dvec3 n1 = glm::cross(glm::dvec3(topology.pointPosition(p1)) - e0,
                                     glm::dvec3(topology.pointPosition(c1)) - e0);
    const glm::dvec3 q0(topology.pointPosition(po.x));
    const glm::dvec3 n2 = glm::cross(glm::dvec3(topology.pointPosition(po.y)) - q0,
                                     glm::dvec3(topology.pointPosition(po.z)) - q0);
    const bool convex = glm::dot(n1, glm::dvec3(topology.pointPosition(c2)) - e0) < 0;
    const glm::dvec3 across = side == CutSide::Above ? -n : n;
    const bool behind1 = glm::dot(n1, across) < 0, behind2 = glm::dot(n2, across) < 0;
    return convex ? (behind1 && behind2) : (behind1 || behind2);
}

// Cut points are written as float positions. Two that round to one float position (a plane
// through a thin triangle, or any cut of a mesh far from the origin, where floats are coarse)
// would weld into one vertex in the written pieces: they are made one cut point here too, the
// segments between them dropped and the sub-triangles they make degenerate left out, so the
// pieces' topology is that of their files. (A crossing that rounds onto an end of its edge has
// made that end an on-plane point, in a new attempt: see cutPointOfEdge.)
inline void CutJob::weldCutPoints() {
    const std::size_t count = s.cutPoints.size();
    if (count < 2) return;
    auto key = [](const glm::vec3& p) {
        const glm::uvec3 b = positionBits(p);
        return FlatMap::Key{b.x, b.y, b.z, 0};
    };
    // Points that round together are neighbours on a cut loop (the two crossings of a thin
    // triangle): a segment whose ends have one position. Elsewhere it takes features smaller
    // than the float spacing, and the cap then reports the coincident points.
    bool any = false;
    for (const Segment& g : s.segments)
        any |= sameFloatPosition(s.cutPoints[g.from].position, s.cutPoints[g.to].position);
    if (!any) return;
    verifyPieces = true;
    s.weldOf.reset(count);
    s.cutRep.resize(count);
    for (std::uint32_t c = 0; c < count; ++c)
        s.cutRep[c] = s.weldOf.insert(key(s.cutPoints[c].position), c).first;
    for (Segment& g : s.segments) {
        g.from = s.cutRep[g.from];
        g.to = s.cutRep[g.to];
    }
    std::erase_if(s.segments, [](const Segment& g) { return g.from == g.to; });
    // A corner's place: its cut point's representative, or (off the plane) its point.
    auto place = [&](const Corner& c) -> std::uint64_t {
        if (c.cutPoint != kNone) return s.cutRep[c.cutPoint];
        const std::uint32_t p = topology.pointOfVertex(c.a);
        if (s.side[p] == 0 && s.pointCut[p] != kNone) return s.cutRep[s.pointCut[p]];
        return (std::uint64_t(1) << 32) | p;
    };
    for (SubTriangle& sub : s.subTriangles) {
        const std::uint64_t a = place(sub.corners[0]), b = place(sub.corners[1]),
                            c = place(sub.corners[2]);
        sub.dropped = a == b || b == c || c == a;
    }
}

inline bool CutJob::beginCut() {
    if (s.segments.empty()) return wholeMesh(); // only touched: nothing is cut
    result.cut = true;
    return true;
}

// 4. Cut loops. Chains that end on an open boundary cannot close; peel them off.
inline void CutJob::peelOpenChains() {
    const std::size_t cutCount = s.cutPoints.size();
    s.degree.assign(cutCount, 0);
    for (const Segment& g : s.segments) {
        ++s.degree[g.from];
        ++s.degree[g.to];
    }
    // Incident segments per cut point (CSR), for peeling and loop tracing.
    s.outOffset.assign(cutCount + 1, 0);
    for (const Segment& g : s.segments) {
        ++s.outOffset[g.from + 1];
        ++s.outOffset[g.to + 1];
    }
    for (std::size_t i = 0; i < cutCount; ++i)
        s.outOffset[i + 1] += s.outOffset[i];
    s.outSegments.resize(s.outOffset[cutCount]);
    std::vector<std::uint32_t>& fill = s.stack;
    fill.assign(s.outOffset.begin(), s.outOffset.end() - 1);
    for (std::uint32_t g = 0; g < s.segments.size(); ++g) {
        s.outSegments[fill[s.segments[g].from]++] = g;
        s.outSegments[fill[s.segments[g].to]++] = g;
    }
    std::vector<std::uint32_t> queue;
    for (std::uint32_t c = 0; c < cutCount; ++c)
        if (s.degree[c] == 1) queue.push_back(c);
    std::uint32_t chainEnds = static_cast<std::uint32_t>(queue.size());
    while (!queue.empty()) {
        std::uint32_t c = queue.back();
        queue.pop_back();
        if (s.degree[c] != 1) continue;
        for (std::uint32_t k = s.outOffset[c]; k < s.outOffset[c + 1]; ++k) {
            Segment& g = s.segments[s.outSegments[k]];
            if (!g.alive) continue;
            g.alive = false;
            --s.degree[g.from];
            --s.degree[g.to];
            std::uint32_t o = g.from == c ? g.to : g.from;
            if (s.degree[o] == 1) queue.push_back(o);
        }
    }
    result.openChains = (chainEnds + 1) / 2;

    for (std::uint32_t c = 0; c < cutCount; ++c)
        result.pinchPoints += s.degree[c] > 2;
}

// 2D frame of the plane, positions of the cut points in it.
inline void CutJob::projectCapPoints() {
    planeFrame(n, planeU, planeV);
    // The local frame's origin: the mesh's bounds centre moved onto the plane (the plane's own
    // point may be far from the mesh).
    const glm::dvec3 centre = topology.volumeSums().reference;
    capOrigin = centre - (glm::dot(n, centre) - offset) * n;
    s.capPoints.clear();
    s.capPointCut.clear();
    s.capSegments.clear();
    for (Segment& g : s.segments) {
        if (!g.alive) continue;
        for (std::uint32_t c : {g.from, g.to}) {
            CutPoint& cp = s.cutPoints[c];
            if (cp.capIndex != kNone) continue;
            glm::dvec3 rel = glm::dvec3(cp.position) - capOrigin;
            cp.plane2d = {glm::dot(rel, planeU), glm::dot(rel, planeV)};
            cp.capIndex = static_cast<std::uint32_t>(s.capPoints.size());
            s.capPoints.push_back(cp.plane2d);
            s.capPointCut.push_back(c);
        }
        s.capSegments.emplace_back(s.cutPoints[g.from].capIndex, s.cutPoints[g.to].capIndex);
    }
}

// Loops (directed, as the cap below runs): counted, holes told by their clockwise turn.
inline void CutJob::countLoops() {
    std::vector<std::uint8_t> used(s.segments.size(), 0);
    for (std::uint32_t g0 = 0; g0 < s.segments.size(); ++g0) {
        if (!s.segments[g0].alive || used[g0]) continue;
        double area2 = 0;
        std::uint32_t g = g0;
        bool closedLoop = false;
        for (std::size_t steps = 0; steps <= s.segments.size(); ++steps) {
            used[g] = 1;
            const Segment& seg = s.segments[g];
            const glm::dvec2& a = s.cutPoints[seg.from].plane2d;
            const glm::dvec2& b = s.cutPoints[seg.to].plane2d;
            area2 += a.x * b.y - a.y * b.x;
            if (seg.to == s.segments[g0].from) {
                closedLoop = true;
                break;
            }
            std::uint32_t next = kNone;
            for (std::uint32_t k = s.outOffset[seg.to]; k < s.outOffset[seg.to + 1]; ++k) {
                std::uint32_t h = s.outSegments[k];
                if (s.segments[h].alive && !used[h] && s.segments[h].from == seg.to) {
                    next = h;
                    break;
                }
            }
            if (next == kNone) break;
            g = next;
        }
        if (!closedLoop) continue;
        ++result.capLoops;
        if (area2 < 0) ++result.holes;
    }
}

// 5. The cap: one constrained Delaunay triangulation for both sides, filled by winding number
//    (each loop directed as the cap below runs along it); each region joins the components it
//    closes (the shells of a hollow box).
inline void CutJob::triangulateCap() {
    s.triangulator.triangulate(s.capPoints, s.capSegments, s.cap,
                               CapTriangulator::FillRule::NonZero);
    capOk = s.cap.ok;
    if (!capOk) {
        warnCap(s.cap.problem, s.cap.hasProblemPoint, s.cap.problemPoint);
    } else if (s.cap.minWinding < 0) {
        // A loop running clockwise with nothing around it: the shell there faces inward with no
        // solid around it (inside out). Capping it either way would give a piece that is not a
        // solid; it stays open.
        capOk = false;
        std::size_t g = 0;
        while (g + 1 < s.capSegments.size() && s.cap.segmentWinding[g] > 0)
            ++g;
        warnCap("a cut loop runs clockwise outside every other loop: the shell there is inside "
                "out (its triangles face inward)",
                true, s.cutPoints[s.capPointCut[s.capSegments[g].x]].plane2d);
    }
    regionBelow.clear();
    regionAbove.clear();
    regionSubmesh.clear();
    if (capOk) {
        s.segmentOf.reset(s.capSegments.size());
        for (std::uint32_t g = 0; g < s.capSegments.size(); ++g) {
            glm::uvec2 k = s.capSegments[g];
            s.segmentOf.insert({std::min(k.x, k.y), std::max(k.x, k.y), 0, 0}, g);
        }
        s.aliveSegments.clear();
        for (std::uint32_t g = 0; g < s.segments.size(); ++g)
            if (s.segments[g].alive) s.aliveSegments.push_back(g);
        if (s.cap.maxWinding > 1) {
            // Shells facing the same way nested one in another (winding 2 inside the inner
            // loop): the regions of the whole triangulation join the shells they are between
            // into one piece, then each loop is capped by its own layer so every cut segment
            // has one cap triangle per side (an even-odd cap would face the inner loop the
            // wrong way).
            joinCapRegions(false);
            layerCap();
            if (capOk)
                result.notes.push_back(
                    "the mesh has shells facing the same way nested one in another (winding " +
                    std::to_string(s.cap.maxWinding) +
                    "): each is capped by its own loop, and volumes count the overlap once per "
                    "shell, as the input's does");
        }
    }
    if (capOk) joinCapRegions(true);
    if (result.openChains) {
        result.notes.push_back("the mesh is open: " + std::to_string(result.openChains) +
                               " cut chain(s) end on its boundary and were not capped");
    }
}

// Each region of s.cap joins the components on both sides of its boundary segments; with
// `assign`, the regions' pieces (and submesh) are recorded for writeCap.
inline void CutJob::joinCapRegions(bool assign) {
    std::vector<std::uint32_t> below(s.cap.regionCount, kNone), above(s.cap.regionCount, kNone);
    std::vector<std::uint32_t> submesh(s.cap.regionCount, 0);
    for (std::size_t f = 0; f < s.cap.triangles.size(); ++f) {
        const glm::uvec3 tri = s.cap.triangles[f];
        const std::uint32_t corners[3] = {tri.x, tri.y, tri.z};
        const std::uint32_t r = s.cap.triangleRegion[f];
        for (int k = 0; k < 3; ++k) {
            if (!(s.cap.constrainedSides[f] & (1u << k))) continue;
            std::uint32_t a = corners[k], b = corners[(k + 1) % 3];
            std::uint32_t g = s.segmentOf.find({std::min(a, b), std::max(a, b), 0, 0});
            if (g == kNone) continue;
            const Segment& seg = s.segments[s.aliveSegments[g]];
            if (below[r] == kNone) {
                below[r] = seg.belowRep;
                above[r] = seg.aboveRep;
                submesh[r] = mesh.triangleSubmesh[seg.triangle];
            } else {
                s.sets.unite(below[r], seg.belowRep);
                s.sets.unite(above[r], seg.aboveRep);
            }
        }
    }
    if (!assign) return;
    regionBelow = std::move(below);
    regionAbove = std::move(above);
    regionSubmesh = std::move(submesh);
    for (std::uint32_t r = 0; r < s.cap.regionCount; ++r)
        if (regionBelow[r] == kNone) {
            capOk = false;
            result.notes.push_back(
                "a cap region has no boundary segment; the cut surface was not capped");
            return;
        }
}

// Nested shells facing one way: layer k is the part of the plane wound k times or more, bounded
// by the segments with winding k on their left; each layer is triangulated on its own points
// only (so no cap vertex of one layer is inside another's), and s.cap becomes their union.
inline void CutJob::layerCap() {
    CapTriangulator::Result& layer = s.layerCap;
    CapTriangulator::Result combined;
    s.layerIndex.assign(s.capPoints.size(), kNone);
    for (int k = 1; k <= s.cap.maxWinding && capOk; ++k) {
        s.layerPoints.clear();
        s.layerSegments.clear();
        s.layerGlobal.clear();
        auto local = [&](std::uint32_t global) {
            if (s.layerIndex[global] == kNone) {
                s.layerIndex[global] = static_cast<std::uint32_t>(s.layerPoints.size());
                s.layerPoints.push_back(s.capPoints[global]);
                s.layerGlobal.push_back(global);
            }
            return s.layerIndex[global];
        };
        for (std::size_t g = 0; g < s.capSegments.size(); ++g)
            if (s.cap.segmentWinding[g] == k) {
                const std::uint32_t a = local(s.capSegments[g].x);
                s.layerSegments.emplace_back(a, local(s.capSegments[g].y));
            }
        for (std::uint32_t global : s.layerGlobal)
            s.layerIndex[global] = kNone;
        s.triangulator.triangulate(s.layerPoints, s.layerSegments, layer,
                                   CapTriangulator::FillRule::EvenOdd);
        if (!layer.ok) {
            capOk = false;
            warnCap(layer.problem, layer.hasProblemPoint, layer.problemPoint);
            return;
        }
        for (std::size_t f = 0; f < layer.triangles.size(); ++f) {
            const glm::uvec3 t = layer.triangles[f];
            combined.triangles.emplace_back(s.layerGlobal[t.x], s.layerGlobal[t.y],
                                            s.layerGlobal[t.z]);
            combined.triangleRegion.push_back(combined.regionCount + layer.triangleRegion[f]);
            combined.constrainedSides.push_back(layer.constrainedSides[f]);
        }
        combined.regionCount += layer.regionCount;
    }
    combined.maxWinding = s.cap.maxWinding;
    s.cap = std::move(combined);
}

// A cut surface that could not be capped: a warning with the place (in the object's
// coordinates) and the input triangle whose cut segment is nearest to it.
inline void CutJob::warnCap(const std::string& problem, bool hasPoint, const glm::dvec2& where) {
    std::string text = "the cut surface was not capped: " + problem;
    if (hasPoint) {
        const glm::dvec3 at = capOrigin + where.x * planeU + where.y * planeV;
        double best = std::numeric_limits<double>::infinity();
        std::uint32_t triangle = kNone;
        for (const Segment& g : s.segments) {
            if (!g.alive) continue;
            const glm::dvec2 a = s.cutPoints[g.from].plane2d, b = s.cutPoints[g.to].plane2d;
            const glm::dvec2 ab = b - a;
            const double len2 = glm::dot(ab, ab);
            const double t = len2 > 0 ? glm::clamp(glm::dot(where - a, ab) / len2, 0.0, 1.0) : 0.0;
            const glm::dvec2 q = a + t * ab - where;
            const double d = glm::dot(q, q);
            if (d < best) {
                best = d;
                triangle = g.triangle;
            }
        }
        text += " at " + formatPoint(glm::vec3(at));
        if (triangle != kNone) text += " (input triangle " + std::to_string(triangle) + ")";
    }
    text += "; the pieces it would close are open";
    result.warnings.push_back(text);
}

} // namespace kage::cutting::detail
