#pragma once

// Internal to kage_cutting (included by PlaneCutter.cpp only): stages 6-8 of a cut job, from the
// pieces' vertices and triangles to the finished report (see CutJob).

#include "runtime/cutting/internal/CutJob.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

namespace kage::cutting::detail {

// 6. Pieces: components in the order of their first input vertex, written in one pass.
inline bool CutJob::preparePieces() {
    // Every union is done: label each node with its root once, so the passes below look labels
    // up instead of walking the forest.
    s.sets.flatten();
    label = s.sets.parent.data();
    s.rootPiece.assign(s.sets.parent.size(), kNone);
    // Triangles per side bound those of each piece on it (exact when a side is one piece, the
    // usual case). The first piece on a side gets that bound up front, so the usual case writes
    // without growing; later pieces on the side start small and grow geometrically (a side
    // bound for each of many pieces would be quadratic in memory and zero fill).
    sideTriangles[0] = fastTriangles[0];
    sideTriangles[1] = fastTriangles[1];
    for (const SubTriangle& sub : s.subTriangles)
        ++sideTriangles[sub.side == CutSide::Above];
    capTriangleCount = capOk ? s.cap.triangles.size() : 0;
    s.pieceMass.clear();
    // The first piece on the side with more triangles (usually the larger half) does not sum its
    // uncut triangles: they are the input's sums (kept by the topology) less those of every other
    // uncut triangle and of the triangles that were split. That needs the input's sums moved to
    // this cut's reference, exact for a closed, consistently oriented surface only.
    deriveOnePiece = result.inputClosed && topology.isConsistentlyOriented();
    derivedSide = sideTriangles[1] > sideTriangles[0];

    // Vertices made for a piece come after its input vertices, written as kExtraBit | n until
    // then (see numberVertices).
    if (vertexCount >= kExtraBit) return fail("the mesh has too many vertices to cut");
    s.vertexRemap.resize(vertexCount);
    remap = s.vertexRemap.data();
    // Each input vertex's position relative to the mass reference (the centre of the mesh's
    // bounds: the local frame, accurate however far the mesh is from the origin or the plane's
    // point from the mesh), in double, converted once (for the vertices of pieces that sum their
    // uncut triangles).
    massReference = topology.volumeSums().reference;
    if (s.relative.size() < vertexCount) s.relative.resize(vertexCount);
    relative = s.relative.data();
    return true;
}

inline std::uint32_t CutJob::pieceOfNode(std::uint32_t node, CutSide side) {
    std::uint32_t r = label[node];
    if (s.rootPiece[r] == kNone) {
        s.rootPiece[r] = static_cast<std::uint32_t>(builds.size());
        PieceBuild& b = builds.emplace_back();
        b.side = side;
        if (!std::exchange(sideHasPiece[side == CutSide::Above], true)) {
            const std::size_t bound = sideTriangles[side == CutSide::Above];
            b.capacity = static_cast<std::uint32_t>(bound + capTriangleCount);
            b.indices.resize(3 * std::size_t(b.capacity));
            b.triangleSubmesh.resize(b.capacity);
            b.sourceVertices.reserve(vertexCount * bound / triangleCount * 9 / 8 + 64);
            if (deriveOnePiece && (side == CutSide::Above) == derivedSide)
                derivedPiece = s.rootPiece[r];
        }
        s.pieceMass.emplace_back();
    }
    return s.rootPiece[r];
}

// Input vertices off the plane belong to exactly one piece (that of their point) and are
// numbered there in input order, in one pass over the vertices; vertices that no non-degenerate
// triangle uses belong to none. Vertices made for a piece (on-plane input vertices, edge
// crossings, cap vertices) come after them: their indices are written as kExtraBit | n and
// resolved once the piece's input vertices are all known.
inline void CutJob::numberVertices() {
    const std::uint32_t* vertexPoint = topology.vertexPoint().data();
    const std::int8_t* side = s.side.data();
    const glm::vec3* position = mesh.positions.data();
    const std::size_t vertices = vertexCount;
    std::uint32_t* const vertexRemap = remap;
    glm::dvec3* const relativeOut = relative;
    const std::uint32_t* const labels = label;
    const glm::dvec3 reference = massReference;
    std::uint32_t derived = derivedPiece; // changes only when a piece is made
    const std::uint8_t* used = nullptr;
    if (!topology.everyVertexUsed()) {
        s.used.assign(vertices, 0);
        for (std::size_t t = 0; t < triangleCount; ++t)
            if (s.triangleCode[t] != kSkip)
                for (int k = 0; k < 3; ++k)
                    s.used[mesh.indices[3 * t + k]] = 1;
        used = s.used.data();
    }
    std::uint32_t listPiece = kNone; // the piece `list` belongs to
    IdList* list = nullptr;
    for (std::size_t vertex = 0; vertex < vertices; ++vertex) {
        const std::uint32_t p = vertexPoint[vertex];
        const int sd = side[p];
        if (sd == 0 || (used && !used[vertex])) {
            vertexRemap[vertex] = kNone;
            continue;
        }
        std::uint32_t piece = s.rootPiece[labels[p]];
        if (piece == kNone || piece != listPiece) {
            if (piece == kNone) { // a new piece (moves the others)
                piece = pieceOfNode(p, sd > 0 ? CutSide::Above : CutSide::Below);
                derived = derivedPiece;
            }
            list = &builds[piece].sourceVertices;
            listPiece = piece;
        }
        vertexRemap[vertex] = list->size();
        list->push_back(static_cast<std::uint32_t>(vertex));
        if (piece != derived) relativeOut[vertex] = glm::dvec3(position[vertex]) - reference;
    }

    // A side with one piece holding input vertices: every uncut triangle on it is in that piece.
    onlyPiece[0] = onlyPiece[1] = kNone;
    std::uint32_t count[2] = {0, 0};
    for (std::uint32_t i = 0; i < builds.size(); ++i) {
        const int k = builds[i].side == CutSide::Above;
        if (count[k]++ == 0) onlyPiece[k] = i;
    }
    for (int k = 0; k < 2; ++k)
        if (count[k] != 1) onlyPiece[k] = kNone;
}

inline std::uint32_t CutJob::newExtraVertex(std::uint32_t piece, const VertexRecipe& recipe) {
    PieceBuild& b = builds[piece];
    b.extraVertices.push_back(recipe);
    return kExtraBit | static_cast<std::uint32_t>(b.extraVertices.size() - 1);
}

inline std::uint32_t CutJob::extraVertex(std::uint32_t piece, const VertexRecipe& recipe,
                                         FlatMap::Key key) {
    PieceBuild& b = builds[piece];
    std::uint32_t index = kExtraBit | static_cast<std::uint32_t>(b.extraVertices.size());
    auto [value, inserted] = s.extraOf.insert(key, index);
    if (inserted) b.extraVertices.push_back(recipe);
    return value;
}

inline std::uint32_t CutJob::cornerIndex(std::uint32_t piece, const Corner& corner) {
    if (corner.cutPoint == kNone) {
        const std::uint32_t r = remap[corner.a];
        if (r != kNone) return r; // off the plane: its point is in this sub-triangle's piece
        return extraVertex(piece, {VertexRecipe::Copy, corner.a, corner.a, 0.0f, kNone},
                           {kExtraCopy | piece, corner.a, 0, 0});
    }
    // The crossing's vertex on this side: by cut point (a hash lookup only for a second render
    // vertex pair, at a UV seam, or a second piece, where loops touch).
    CutVertex& slot = s.cutVertex[2 * corner.cutPoint + (builds[piece].side == CutSide::Above)];
    if (slot.piece == piece && slot.a == corner.a && slot.b == corner.b) return slot.index;
    const CutPoint& c = s.cutPoints[corner.cutPoint];
    const VertexRecipe recipe{VertexRecipe::Interpolate, corner.a, corner.b,
                              static_cast<float>(c.t), corner.cutPoint};
    if (slot.piece == kNone) {
        slot = {piece, corner.a, corner.b, newExtraVertex(piece, recipe)};
        return slot.index;
    }
    return extraVertex(piece, recipe, {piece, corner.cutPoint, corner.a, corner.b});
}

// The split parts (or the one part) of a special triangle, each written directly into its piece.
inline void CutJob::writeSubTriangles(const SpecialInfo& info) {
    auto cornerPosition = [&](const Corner& c) -> const glm::vec3& {
        return c.cutPoint == kNone ? mesh.positions[c.a] : s.cutPoints[c.cutPoint].position;
    };
    for (std::uint32_t k = info.firstSub; k < info.firstSub + info.subCount; ++k) {
        const SubTriangle& sub = s.subTriangles[k];
        if (sub.dropped) {
            subPiece[k] = kNone;
            continue;
        }
        const std::uint32_t piece = subPiece[k] = pieceOfNode(sub.rep, sub.side);
        std::uint32_t i0 = cornerIndex(piece, sub.corners[0]);
        std::uint32_t i1 = cornerIndex(piece, sub.corners[1]);
        std::uint32_t i2 = cornerIndex(piece, sub.corners[2]);
        PieceBuild& b = builds[piece];
        b.reserveOne();
        if ((i0 | i1 | i2) & kExtraBit) b.extraSlots.push_back(b.written);
        b.indices[3 * b.written] = i0;
        b.indices[3 * b.written + 1] = i1;
        b.indices[3 * b.written + 2] = i2;
        b.triangleSubmesh[b.written++] = mesh.triangleSubmesh[sub.triangle];
        s.pieceMass[piece].add(cornerPosition(sub.corners[0]), cornerPosition(sub.corners[1]),
                               cornerPosition(sub.corners[2]), massReference);
    }
}

// Triangles in input order (the split parts where their triangle was), with each piece's volume
// and moment summed on the way (relative to the plane's point, as computeMassProperties would sum
// the finished mesh: the figures match it up to rounding).
inline bool CutJob::writeTriangles() {
    s.extraOf.reset(s.cutPoints.size() + 64);
    s.cutVertex.assign(2 * s.cutPoints.size(), CutVertex{});
    subPiece.assign(s.subTriangles.size(), 0);
    std::size_t next = 0;
    const std::uint32_t* idx = mesh.indices.data();
    const glm::vec3* position = mesh.positions.data();
    const std::size_t submeshCount = mesh.submeshes.size();
    const std::uint32_t* vertexPoint = topology.vertexPoint().data();
    const std::size_t vertices = vertexCount, triangles = triangleCount;
    const std::uint32_t* const vertexRemap = remap;
    const glm::dvec3* const relativeIn = relative;
    const std::uint32_t* const labels = label;
    const std::uint32_t only[2] = {onlyPiece[0], onlyPiece[1]};
    // Runs of triangles of one piece go through locals (one flush per run).
    std::uint32_t runPiece = kNone;
    PieceBuild* run = nullptr;
    std::uint32_t* runIndices = nullptr;
    std::uint32_t* runSubmesh = nullptr;
    std::uint32_t runWritten = 0, runCapacity = 0;
    // Two sums, for even and odd triangles: two dependency chains instead of one.
    MassSums runMass, runMassOdd;
    bool runSums = true; // false for the derived piece
    // Forced inline with addRelative: calls cost ~5% of a 100k cut.
    auto flush = [&](std::uint32_t piece) __attribute__((always_inline)) {
        if (run) {
            run->written = runWritten;
            const double volume6 = runMass.volume6 + runMassOdd.volume6;
            const glm::dvec3 moment = runMass.moment + runMassOdd.moment;
            s.pieceMass[runPiece].volume6 += volume6;
            s.pieceMass[runPiece].moment += moment;
            otherUncut.volume6 += volume6;
            otherUncut.moment += moment;
        }
        runPiece = piece;
        runMass = MassSums{};
        runMassOdd = MassSums{};
        if (piece == kNone) {
            run = nullptr;
            return;
        }
        run = &builds[piece];
        runSums = piece != derivedPiece;
        runIndices = run->indices.data();
        runSubmesh = run->triangleSubmesh.data();
        runWritten = run->written;
        runCapacity = run->capacity;
    };
    const std::uint8_t* codes = s.triangleCode.data();
    const std::uint32_t* triangleSubmesh = mesh.triangleSubmesh.data();
    // A run of uncut triangles of a side's only piece, from u on: no piece lookups, and no room
    // checks (the side's first piece has room for all of the side's triangles). Stops at the
    // run's end or at a triangle with an index out of range; returns where.
    auto uncutRun = [&]<bool kSums>(std::size_t u, std::uint8_t runCode) {
        std::uint32_t w = runWritten;
        for (; u < triangles && codes[u] == runCode; ++u) {
            const std::uint32_t v0 = idx[3 * u], v1 = idx[3 * u + 1], v2 = idx[3 * u + 2];
            const std::uint32_t submesh = triangleSubmesh[u];
            if ((v0 >= vertices) | (v1 >= vertices) | (v2 >= vertices) | (submesh >= submeshCount))
                break;
            std::uint32_t* dst = runIndices + 3 * w;
            dst[0] = vertexRemap[v0];
            dst[1] = vertexRemap[v1];
            dst[2] = vertexRemap[v2];
            runSubmesh[w++] = submesh;
            if constexpr (kSums)
                (u & 1 ? runMassOdd : runMass)
                    .addRelative(relativeIn[v0], relativeIn[v1], relativeIn[v2]);
        }
        runWritten = w;
        return u;
    };
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint8_t code = codes[t];
        if (code == kSkip) continue;
        if (code != kSpecial && only[code] != kNone) {
            if (only[code] != runPiece) flush(only[code]);
            const std::size_t end = runSums ? uncutRun.template operator()<true>(t, code)
                                            : uncutRun.template operator()<false>(t, code);
            if (end < triangles && codes[end] == code) return fail(*checkTriangle(end));
            t = end - 1;
            continue;
        }
        if (code != kSpecial) {
            const std::uint32_t v0 = idx[3 * t], v1 = idx[3 * t + 1], v2 = idx[3 * t + 2];
            const std::uint32_t submesh = triangleSubmesh[t];
            if ((v0 >= vertices) | (v1 >= vertices) | (v2 >= vertices) | (submesh >= submeshCount))
                return fail(*checkTriangle(t));
            // One of several pieces on the side: by the first corner's point.
            const std::uint32_t piece = s.rootPiece[labels[vertexPoint[v0]]];
            if (piece != runPiece) flush(piece);
            if (runWritten == runCapacity) {
                run->written = runWritten;
                run->reserveOne();
                runIndices = run->indices.data();
                runSubmesh = run->triangleSubmesh.data();
                runCapacity = run->capacity;
            }
            std::uint32_t* dst = runIndices + 3 * runWritten;
            dst[0] = vertexRemap[v0];
            dst[1] = vertexRemap[v1];
            dst[2] = vertexRemap[v2];
            runSubmesh[runWritten++] = submesh;
            if (runSums)
                (t & 1 ? runMassOdd : runMass)
                    .addRelative(relativeIn[v0], relativeIn[v1], relativeIn[v2]);
        } else {
            const SpecialInfo& info = s.specialInfo[next++];
            splitInput.add(position[idx[3 * t]], position[idx[3 * t + 1]], position[idx[3 * t + 2]],
                           massReference);
            flush(kNone); // the sub-triangles' pieces write directly
            writeSubTriangles(info);
        }
    }
    flush(kNone);
    for (PieceBuild& b : builds)
        b.triangleCount = b.written + static_cast<std::uint32_t>(capTriangleCount);
    return true;
}

// Cap UVs: the whole cut surface scaled uniformly into the UV region, lower-left aligned.
inline void CutJob::computeCapUvFrame() {
    capMin = glm::dvec2(std::numeric_limits<double>::infinity());
    capMax = glm::dvec2(-std::numeric_limits<double>::infinity());
    for (const glm::dvec2& q : s.capPoints) {
        capMin = glm::min(capMin, q);
        capMax = glm::max(capMax, q);
    }
    regionMin = glm::dvec2(options.capUvRegion.min);
    regionMax = glm::dvec2(options.capUvRegion.max);
    const glm::dvec2 regionSize = glm::max(regionMax - regionMin, glm::dvec2(0.0));
    const glm::dvec2 capSize = capMax - capMin;
    uvScale = 0;
    if (capSize.x > 0 || capSize.y > 0)
        uvScale = std::min(
            capSize.x > 0 ? regionSize.x / capSize.x : std::numeric_limits<double>::infinity(),
            capSize.y > 0 ? regionSize.y / capSize.y : std::numeric_limits<double>::infinity());
}

// Each cap point's vertex on each side, by cap point (a hash lookup only where a point is in caps
// of two pieces on one side: where loops touch).
inline std::uint32_t CutJob::capVertex(std::uint32_t piece, CutSide side, std::uint32_t capIndex,
                                       std::uint32_t cut) {
    std::pair<std::uint32_t, std::uint32_t>& slot =
        s.capVertex[2 * capIndex + (side == CutSide::Above)];
    if (slot.first == piece) return slot.second;
    const CutPoint& c = s.cutPoints[cut];
    const VertexRecipe recipe{VertexRecipe::Cap, c.vertexA, c.vertexB, c.vertexT, cut};
    if (slot.first == kNone) {
        slot = {piece, newExtraVertex(piece, recipe)};
        return slot.second;
    }
    return extraVertex(piece, recipe, {kExtraCap | piece, cut, 0, 0});
}

// Cap triangles, mirrored: counter-clockwise about +n for the piece below, reversed above.
inline void CutJob::writeCap() {
    if (!capOk) return;
    s.capVertex.assign(2 * s.capPoints.size(), {kNone, 0});
    for (std::size_t f = 0; f < s.cap.triangles.size(); ++f) {
        const glm::uvec3 tri = s.cap.triangles[f];
        const std::uint32_t capIndex[3] = {tri.x, tri.y, tri.z};
        const std::uint32_t r = s.cap.triangleRegion[f];
        const std::uint32_t cuts[3] = {s.capPointCut[tri.x], s.capPointCut[tri.y],
                                       s.capPointCut[tri.z]};
        for (CutSide side : {CutSide::Below, CutSide::Above}) {
            std::uint32_t piece =
                s.rootPiece[label[side == CutSide::Below ? regionBelow[r] : regionAbove[r]]];
            if (piece == kNone) continue;
            std::uint32_t corner[3];
            for (int k = 0; k < 3; ++k)
                corner[k] = capVertex(piece, side, capIndex[k], cuts[k]);
            PieceBuild& b = builds[piece];
            b.reserveOne();
            const bool below = side == CutSide::Below;
            b.indices[3 * b.written] = corner[0];
            b.indices[3 * b.written + 1] = corner[below ? 1 : 2];
            b.indices[3 * b.written + 2] = corner[below ? 2 : 1];
            b.triangleSubmesh[b.written++] = regionSubmesh[r];
            ++b.capTriangles;
            const glm::vec3& p0 = s.cutPoints[cuts[0]].position;
            const glm::vec3& p1 = s.cutPoints[cuts[1]].position;
            const glm::vec3& p2 = s.cutPoints[cuts[2]].position;
            if (below)
                s.pieceMass[piece].add(p0, p1, p2, massReference);
            else
                s.pieceMass[piece].add(p0, p2, p1, massReference);
        }
    }
}

// Openness: a piece is open where the input's boundary or an uncapped segment reaches it.
inline void CutJob::markOpenPieces() {
    if (!result.inputClosed) {
        for (std::uint32_t e : topology.boundaryEdges())
            for (std::uint32_t t : topology.edgeTriangles(e)) {
                if (s.triangleCode[t] == kSkip) continue;
                if (s.triangleCode[t] != kSpecial) {
                    builds[s.rootPiece[label[trianglePoints[3 * t]]]].open = true;
                    continue;
                }
                const SpecialInfo& info = s.specialInfo[s.triangleSpecial[t]];
                for (std::uint32_t k = info.firstSub; k < info.firstSub + info.subCount; ++k)
                    if (subPiece[k] != kNone) builds[subPiece[k]].open = true;
            }
    }
    for (const Segment& g : s.segments)
        if (!g.alive || !capOk) {
            for (std::uint32_t rep : {g.belowRep, g.aboveRep}) {
                std::uint32_t piece = s.rootPiece[label[rep]];
                if (piece != kNone) builds[piece].open = true;
            }
        }
}

// Made vertices come after the piece's input vertices.
inline void CutJob::resolveMadeVertices() {
    for (PieceBuild& b : builds) {
        const std::uint32_t base = static_cast<std::uint32_t>(b.sourceVertices.size());
        auto resolve = [&](std::uint32_t triangle) {
            for (int k = 0; k < 3; ++k) {
                std::uint32_t& i = b.indices[3 * triangle + k];
                if (i & kExtraBit) i = base + (i & ~kExtraBit);
            }
        };
        for (std::uint32_t t : b.extraSlots)
            resolve(t);
        for (std::uint32_t t = b.written - b.capTriangles; t < b.written; ++t)
            resolve(t);
    }
}

// The derived piece's uncut triangles: the input's sums, moved to this cut's reference, less the
// other uncut and the split triangles'. Its split parts and cap were summed as they were written
// (with the rounded crossing points: the pieces' figures are those of their meshes).
inline void CutJob::deriveUncutSums() {
    if (derivedPiece == kNone) return;
    const geometry::Topology::VolumeSums& input = topology.volumeSums();
    MassSums& m = s.pieceMass[derivedPiece];
    m.volume6 += input.volume6 - otherUncut.volume6 - splitInput.volume6;
    m.moment += input.moment + 4.0 * input.volume6 * (input.reference - massReference) -
                otherUncut.moment - splitInput.moment;
}

// 7. Assemble the meshes.
inline void CutJob::assemblePieces() {
    result.pieces.resize(builds.size());
    for (std::size_t pi = 0; pi < builds.size(); ++pi)
        assemblePiece(builds[pi], result.pieces[pi], s.pieceMass[pi]);
}

// Every vertex array of a piece: its input vertices gathered, then its made vertices; returns the
// bounds of the positions.
inline geometry::Aabb CutJob::gatherAttributes(const PieceBuild& b, geometry::Mesh& out) const {
    const glm::vec3 capNormal(n);
    const glm::vec4 capTangent(glm::vec3(planeU), 1.0f);
    const std::size_t base = b.sourceVertices.size();
    const std::size_t count = base + b.extraVertices.size();
    const bool below = b.side == CutSide::Below;
    // Each array is built in place (no zero fill before the copy).
    auto gather = [&](auto& dst, const auto& src, auto&& make) {
        if (src.empty()) return;
        using T = typename std::decay_t<decltype(src)>::value_type;
        dst.reserve(count);
        const std::uint32_t* from = b.sourceVertices.data();
        dst.assign(GatherIterator<T>{src.data(), from}, GatherIterator<T>{src.data(), from + base});
        for (std::size_t i = 0; i < b.extraVertices.size(); ++i)
            dst.push_back(make(b.extraVertices[i], src));
    };
    // Positions, with the bounds on the way.
    glm::vec3 lo(std::numeric_limits<float>::infinity()),
        hi(-std::numeric_limits<float>::infinity());
    gather(out.positions, mesh.positions, [&](const VertexRecipe& r, const auto& src) {
        return r.kind == VertexRecipe::Copy ? src[r.a] : s.cutPoints[r.cutPoint].position;
    });
    {
        // Two independent min/max chains (the loop is latency bound).
        auto extend =
            [](glm::vec3 & l, glm::vec3 & h, const glm::vec3& q) __attribute__((always_inline)) {
            l.x = q.x < l.x ? q.x : l.x, l.y = q.y < l.y ? q.y : l.y, l.z = q.z < l.z ? q.z : l.z;
            h.x = q.x > h.x ? q.x : h.x, h.y = q.y > h.y ? q.y : h.y, h.z = q.z > h.z ? q.z : h.z;
        };
        glm::vec3 lo2 = lo, hi2 = hi;
        const glm::vec3* q = out.positions.data();
        const std::size_t m = out.positions.size();
        std::size_t i = 0;
        for (; i + 1 < m; i += 2) {
            extend(lo, hi, q[i]);
            extend(lo2, hi2, q[i + 1]);
        }
        if (i < m) extend(lo, hi, q[i]);
        lo = glm::min(lo, lo2);
        hi = glm::max(hi, hi2);
    }
    gather(out.normals, mesh.normals, [&](const VertexRecipe& r, const auto& src) {
        if (r.kind == VertexRecipe::Copy) return src[r.a];
        if (r.kind == VertexRecipe::Cap) return below ? capNormal : -capNormal;
        glm::vec3 m = glm::mix(src[r.a], src[r.b], r.t);
        float l = glm::length(m);
        return l > 0 ? m / l : src[r.a];
    });
    gather(out.tangents, mesh.tangents, [&](const VertexRecipe& r, const auto& src) {
        if (r.kind == VertexRecipe::Copy) return src[r.a];
        // Caps: tangent along +u of the cap UVs; bitangent cross(normal, tangent) * w along +v.
        if (r.kind == VertexRecipe::Cap)
            return below ? capTangent : glm::vec4(glm::vec3(planeU), -1.0f);
        glm::vec3 m = glm::mix(glm::vec3(src[r.a]), glm::vec3(src[r.b]), r.t);
        float l = glm::length(m);
        const glm::vec4& near = r.t < 0.5f ? src[r.a] : src[r.b];
        return l > 0 ? glm::vec4(m / l, near.w) : near;
    });
    auto uvMake = [&](const VertexRecipe& r, const auto& src) {
        if (r.kind == VertexRecipe::Copy) return src[r.a];
        if (r.kind == VertexRecipe::Cap) return capUv(s.cutPoints[r.cutPoint]);
        return glm::mix(src[r.a], src[r.b], r.t);
    };
    gather(out.uv0, mesh.uv0, uvMake);
    gather(out.uv1, mesh.uv1, uvMake);
    gather(out.colors, mesh.colors, [&](const VertexRecipe& r, const auto& src) {
        return r.kind == VertexRecipe::Copy ? src[r.a] : glm::mix(src[r.a], src[r.b], r.t);
    });
    // Skinning is not interpolated across joints: the nearer end's influences are kept.
    gather(out.skinWeights, mesh.skinWeights, [&](const VertexRecipe& r, const auto& src) {
        return r.kind == VertexRecipe::Copy || r.t < 0.5f ? src[r.a] : src[r.b];
    });
    gather(out.skinJoints, mesh.skinJoints, [&](const VertexRecipe& r, const auto& src) {
        return r.kind == VertexRecipe::Copy || r.t < 0.5f ? src[r.a] : src[r.b];
    });
    return {lo, hi};
}

inline void CutJob::assemblePiece(PieceBuild& b, CutPiece& piece, const MassSums& mass) {
    geometry::Mesh& out = piece.mesh;
    piece.side = b.side;
    piece.bounds = gatherAttributes(b, out);
    b.indices.resize(3 * b.written);
    b.triangleSubmesh.resize(b.written);
    if (b.written + b.written / 4 + 64 < b.triangleSubmesh.capacity()) {
        // One of several pieces on its side: do not keep the side's worth of memory.
        b.indices.shrink_to_fit();
        b.triangleSubmesh.shrink_to_fit();
    }
    out.indices = std::move(b.indices);
    out.triangleSubmesh = std::move(b.triangleSubmesh);
    out.submeshes = mesh.submeshes;

    piece.closed = !b.open;
    piece.capTriangleCount = b.capTriangles;
    piece.hasCap = b.capTriangles > 0;
    piece.volume = mass.volume6 / 6.0;
    piece.centerOfMass =
        mass.volume6 != 0 ? massReference + mass.moment / (4.0 * mass.volume6) : massReference;
    if (piece.hasCap) {
        double area = 0;
        glm::dvec3 centre(0.0);
        const std::size_t first = out.triangleCount() - b.capTriangles;
        for (std::size_t t = first; t < out.triangleCount(); ++t) {
            glm::dvec3 a(out.positions[out.indices[3 * t]]),
                bb(out.positions[out.indices[3 * t + 1]]), c(out.positions[out.indices[3 * t + 2]]);
            double ar = 0.5 * glm::length(glm::cross(bb - a, c - a));
            area += ar;
            centre += ar * (a + bb + c) / 3.0;
        }
        piece.capArea = area;
        piece.capCenter =
            area > 0 ? centre / area : glm::dvec3(out.positions[out.indices[3 * first]]);
    }
}

// A closed shell with negative volume is a cavity (the inside of a hollow box the plane missed):
// it belongs to the piece around it, not to a piece of its own.
inline void CutJob::mergeCavities() {
    if (!result.inputClosed) return;
    for (std::size_t i = 0; i < result.pieces.size(); ++i) {
        CutPiece& cavity = result.pieces[i];
        if (!(cavity.volume < 0) || cavity.hasCap || !cavity.closed ||
            cavity.mesh.positions.empty())
            continue;
        const glm::dvec3 probe(cavity.mesh.positions[cavity.mesh.indices[0]]);
        std::size_t best = kNone;
        double bestWinding = 0.5;
        for (std::size_t j = 0; j < result.pieces.size(); ++j) {
            const CutPiece& host = result.pieces[j];
            if (j == i || host.side != cavity.side || !(host.volume > 0) ||
                !host.bounds.contains(cavity.bounds.min) ||
                !host.bounds.contains(cavity.bounds.max))
                continue;
            double w = windingNumber(host.mesh, probe);
            if (w > bestWinding) {
                bestWinding = w;
                best = j;
            }
        }
        if (best == kNone) continue;
        mergeCavity(cavity, result.pieces[best]);
    }
    std::erase_if(result.pieces, [](const CutPiece& p) { return p.mesh.positions.empty(); });
}

// Where the cutter's own bookkeeping cannot vouch for the pieces (an input that is not
// consistently oriented, cut points welded by float rounding), each finished mesh is checked:
// closed means watertight, manifold along its edges and consistently oriented, and the volume
// and centre of mass are the mesh's own. Pieces left with no triangle are dropped.
inline void CutJob::checkPieces() {
    if (!verifyPieces) return;
    std::erase_if(result.pieces, [](const CutPiece& p) { return p.mesh.triangleCount() == 0; });
    for (CutPiece& piece : result.pieces) {
        const geometry::Topology& t = piece.mesh.topology();
        const bool closed = t.isClosed() && t.isConsistentlyOriented();
        if (piece.closed && !closed) {
            // The cutter closed it but its file would not be: cut points welded by rounding
            // met in a way that leaves a non-manifold or open edge.
            brokenByRounding = true;
            const std::uint32_t e = !t.nonManifoldEdges().empty() ? t.nonManifoldEdges().front()
                                    : !t.boundaryEdges().empty()  ? t.boundaryEdges().front()
                                                                  : geometry::Topology::kNone;
            std::string where;
            if (e != geometry::Topology::kNone)
                where = " at edge " + formatPoint(t.pointPosition(t.edge(e).a)) + " - " +
                        formatPoint(t.pointPosition(t.edge(e).b));
            result.warnings.push_back("a piece is not closed once its cut points are rounded to "
                                      "32-bit floats" +
                                      where + "; it is reported open");
        }
        piece.closed = closed;
        finishPieceProperties(piece, topology.volumeSums().reference);
    }
}

inline void CutJob::mergeCavity(CutPiece& cavity, CutPiece& host) {
    geometry::Mesh& into = host.mesh;
    const geometry::Mesh& from = cavity.mesh;
    const std::uint32_t base = static_cast<std::uint32_t>(into.positions.size());
    auto appendArray = [](auto& dst, const auto& src) {
        dst.insert(dst.end(), src.begin(), src.end());
    };
    appendArray(into.positions, from.positions);
    appendArray(into.normals, from.normals);
    appendArray(into.tangents, from.tangents);
    appendArray(into.uv0, from.uv0);
    appendArray(into.uv1, from.uv1);
    appendArray(into.colors, from.colors);
    appendArray(into.skinWeights, from.skinWeights);
    appendArray(into.skinJoints, from.skinJoints);
    // The cavity goes before the host's cap, which stays the last triangles.
    const std::size_t capStart = 3 * (into.triangleCount() - host.capTriangleCount);
    std::vector<std::uint32_t> shifted(from.indices);
    for (std::uint32_t& x : shifted)
        x += base;
    into.indices.insert(into.indices.begin() + static_cast<std::ptrdiff_t>(capStart),
                        shifted.begin(), shifted.end());
    into.triangleSubmesh.insert(into.triangleSubmesh.begin() +
                                    static_cast<std::ptrdiff_t>(capStart / 3),
                                from.triangleSubmesh.begin(), from.triangleSubmesh.end());
    double volume = host.volume + cavity.volume;
    host.centerOfMass =
        (host.volume * host.centerOfMass + cavity.volume * cavity.centerOfMass) / volume;
    host.volume = volume;
    cavity.mesh = geometry::Mesh{};
    cavity.volume = 0;
}

// 8. Order (above first, each side by descending volume), mass shares, the fixed point.
inline void CutJob::orderPieces() {
    std::vector<std::size_t> order(result.pieces.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const CutPiece& pa = result.pieces[a];
        const CutPiece& pb = result.pieces[b];
        if (pa.side != pb.side) return pa.side == CutSide::Above;
        return pa.volume > pb.volume;
    });
    std::vector<CutPiece> sorted;
    sorted.reserve(order.size());
    for (std::size_t i : order)
        sorted.push_back(std::move(result.pieces[i]));
    result.pieces = std::move(sorted);

    double totalVolume = 0;
    for (const CutPiece& piece : result.pieces)
        totalVolume += std::max(piece.volume, 0.0);
    for (CutPiece& piece : result.pieces)
        piece.mass = totalVolume > 0 ? options.mass * std::max(piece.volume, 0.0) / totalVolume
                                     : options.mass / double(result.pieces.size());
}

inline void CutJob::findFixedPoint() {
    if (!options.fixedPoint) return;
    const glm::dvec3 f = *options.fixedPoint;
    const double d = glm::dot(n, f) - offset;
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < result.pieces.size(); ++i) {
        const CutPiece& piece = result.pieces[i];
        if (d > tolerance && piece.side != CutSide::Above) continue;
        if (d < -tolerance && piece.side != CutSide::Below) continue;
        glm::dvec3 lo = glm::dvec3(piece.bounds.min) - tolerance,
                   hi = glm::dvec3(piece.bounds.max) + tolerance;
        if (glm::all(glm::lessThanEqual(lo, f)) && glm::all(glm::lessThanEqual(f, hi)))
            candidates.push_back(i);
    }
    if (candidates.size() == 1) {
        result.pieces[candidates[0]].holdsFixedPoint = true;
    } else if (candidates.size() > 1) {
        // Boxes overlap: the piece around the point has the largest winding number (a point
        // on a piece's surface has a positive share of it, e.g. 1/8 at a box corner).
        std::size_t best = candidates[0];
        double bestWinding = -1;
        for (std::size_t i : candidates) {
            double w = windingNumber(result.pieces[i].mesh, f);
            if (w > bestWinding + 1e-9) {
                bestWinding = w;
                best = i;
            }
        }
        if (bestWinding > 1e-3) result.pieces[best].holdsFixedPoint = true;
    }
}

} // namespace kage::cutting::detail
