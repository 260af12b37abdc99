#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/DisjointSets.h"

#include "runtime/cutting/CapTriangulator.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <compare>
#include <iterator>
#include <limits>
#include <numeric>
#include <sstream>
#include <type_traits>
#include <utility>

namespace kage::cutting {

using geometry::Mesh;
using geometry::Topology;

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

/** Open-addressing hash map from four 32-bit words to a 32-bit value other than kNone (the
 *  mark of an empty slot). reset() keeps the storage, so a cutter reused across cuts does not
 *  allocate for its lookups. */
class FlatMap {
public:
    struct Key {
        std::uint32_t a = 0, b = 0, c = 0, d = 0;
        bool operator==(const Key&) const = default;
    };

    void reset(std::size_t expected) {
        std::size_t capacity = std::bit_ceil(std::max<std::size_t>(64, expected * 2));
        if (m_slots.size() < capacity) m_slots.resize(capacity);
        m_mask = capacity - 1;
        std::fill(m_slots.begin(), m_slots.begin() + static_cast<std::ptrdiff_t>(capacity), Slot{});
        m_size = 0;
    }
    /** The value for `key`, inserting `value` when missing; second is true when inserted. */
    std::pair<std::uint32_t, bool> insert(const Key& key, std::uint32_t value) {
        if ((m_size + 1) * 10 > (m_mask + 1) * 7) grow();
        std::size_t i = hash(key) & m_mask;
        while (m_slots[i].value != kNone) {
            if (m_slots[i].key == key) return {m_slots[i].value, false};
            i = (i + 1) & m_mask;
        }
        m_slots[i] = {key, value};
        ++m_size;
        return {value, true};
    }
    std::uint32_t find(const Key& key) const {
        std::size_t i = hash(key) & m_mask;
        while (m_slots[i].value != kNone) {
            if (m_slots[i].key == key) return m_slots[i].value;
            i = (i + 1) & m_mask;
        }
        return kNone;
    }

private:
    struct Slot {
        Key key;
        std::uint32_t value = kNone;
    };
    static std::size_t hash(const Key& k) {
        std::uint64_t h = (std::uint64_t(k.a) * 0x9E3779B97F4A7C15ull) ^
                          (std::uint64_t(k.b) * 0xC2B2AE3D27D4EB4Full) ^
                          (std::uint64_t(k.c) * 0x165667B19E3779F9ull) ^
                          (std::uint64_t(k.d) * 0x27D4EB2F165667C5ull);
        return static_cast<std::size_t>(h ^ (h >> 31));
    }
    void grow() {
        std::vector<Slot> old(m_slots.begin(),
                              m_slots.begin() + static_cast<std::ptrdiff_t>(m_mask + 1));
        std::size_t capacity = (m_mask + 1) * 2;
        m_slots.assign(capacity, Slot{});
        m_mask = capacity - 1;
        m_size = 0;
        for (const Slot& s : old)
            if (s.value != kNone) insert(s.key, s.value);
    }
    std::vector<Slot> m_slots;
    std::size_t m_mask = 0;
    std::size_t m_size = 0;
};

/** Where a vertex of an output piece comes from. */
struct VertexRecipe {
    enum Kind : std::uint8_t { Copy, Interpolate, Cap };
    Kind kind = Copy;
    std::uint32_t a = 0, b = 0; // render vertices (b unused for Copy)
    float t = 0;                // Interpolate: attribute = mix(a, b, t)
    std::uint32_t cutPoint = kNone;
};

/** A corner of a triangle being emitted: an input vertex, or the new vertex where the edge
 *  between render vertices a and b (in cut-point order) meets the plane. */
struct Corner {
    std::uint32_t cutPoint = kNone; // kNone: input vertex `a`
    std::uint32_t a = 0, b = 0;
};

struct SubTriangle {
    std::uint32_t triangle = 0; // input triangle (submesh)
    std::uint32_t rep = 0;      // union-find node of its side's component
    CutSide side = CutSide::Below;
    Corner corners[3];
};

/** A point of the cut: an on-plane point or the crossing of an edge, identified by topology. */
struct CutPoint {
    std::uint32_t pointA = kNone, pointB = kNone; // pointB == kNone: on-plane point pointA
    double t = 0;                                 // along pointA -> pointB
    glm::vec3 position{0.0f};
    std::uint32_t vertexA = 0, vertexB = 0; // a render vertex pair for the cap's other attributes
    float vertexT = 0;
    glm::dvec2 plane2d{0.0};
    std::uint32_t capIndex = kNone; // index among the points given to the CDT
    std::uint32_t edge = kNone;     // the topology's edge pointA-pointB
};

/** A piece of the cut curve, directed as the cap of the piece below runs along it. */
struct Segment {
    std::uint32_t from = 0, to = 0; // cut points
    std::uint32_t belowRep = 0, aboveRep = 0;
    std::uint32_t triangle = 0; // the input triangle below it (its submesh colours the cap)
    bool alive = true;
};

/** The vertex made for a cut point on one side: in `piece`, between render vertices a and b. */
struct CutVertex {
    std::uint32_t piece = kNone, a = 0, b = 0, index = 0;
};

struct SpecialInfo {
    CutSide side = CutSide::Below;
    bool split = false;
    std::uint32_t rep = kNone;
    std::uint32_t firstSub = 0, subCount = 0;
};

/** A growable array of ids without the zero fill of std::vector::resize and with an inline
 *  append (the vertex pass appends every vertex). */
class IdList {
public:
    std::uint32_t size() const { return m_size; }
    const std::uint32_t* data() const { return m_data.get(); }
    void reserve(std::size_t n) {
        if (n > m_capacity) regrow(n);
    }
    void push_back(std::uint32_t id) {
        if (m_size == m_capacity) regrow(2 * std::size_t(m_capacity) + 64);
        m_data[m_size++] = id;
    }

private:
    [[gnu::noinline]] void regrow(std::size_t n) {
        std::unique_ptr<std::uint32_t[]> grown(new std::uint32_t[n]);
        std::copy(m_data.get(), m_data.get() + m_size, grown.get());
        m_data = std::move(grown);
        m_capacity = static_cast<std::uint32_t>(n);
    }
    std::unique_ptr<std::uint32_t[]> m_data;
    std::uint32_t m_size = 0, m_capacity = 0;
};

struct PieceBuild {
    CutSide side = CutSide::Below;
    IdList sourceVertices;                   // input vertices, in input order
    std::vector<VertexRecipe> extraVertices; // appended after them
    std::vector<std::uint32_t> indices;
    std::vector<std::uint32_t> triangleSubmesh;
    std::vector<std::uint32_t> extraSlots; // triangles (before the cap) with a made vertex
    std::uint32_t triangleCount = 0;
    std::uint32_t written = 0;  // triangles written into indices
    std::uint32_t capacity = 0; // triangles indices and triangleSubmesh have room for

    /** Room for one more triangle: geometric growth (pieces after the first on a side). */
    void reserveOne() {
        if (written < capacity) return;
        capacity = std::max<std::uint32_t>(2 * capacity, 32);
        indices.resize(3 * std::size_t(capacity));
        triangleSubmesh.resize(capacity);
    }
    std::uint32_t capTriangles = 0;
    bool open = false;
};

/** Reads src[index[i]]: fills a vector from a gather in one pass (vector::assign). */
template <typename T> struct GatherIterator {
    using iterator_category = std::random_access_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = const T*;
    using reference = const T&;
    const T* src = nullptr;
    const std::uint32_t* index = nullptr;
    const T& operator*() const { return src[*index]; }
    const T& operator[](difference_type i) const { return src[index[i]]; }
    GatherIterator& operator++() {
        ++index;
        return *this;
    }
    GatherIterator operator++(int) {
        GatherIterator old = *this;
        ++index;
        return old;
    }
    GatherIterator& operator--() {
        --index;
        return *this;
    }
    GatherIterator& operator+=(difference_type n) {
        index += n;
        return *this;
    }
    GatherIterator operator+(difference_type n) const { return {src, index + n}; }
    difference_type operator-(const GatherIterator& o) const { return index - o.index; }
    bool operator==(const GatherIterator& o) const { return index == o.index; }
    auto operator<=>(const GatherIterator& o) const { return index <=> o.index; }
};

/** Largest value (0 when empty), in eight independent lanes so the compiler vectorises it. */
std::uint32_t maxOf(const std::vector<std::uint32_t>& values) {
    std::uint32_t lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const std::uint32_t* v = values.data();
    const std::size_t n = values.size(), blocked = n & ~std::size_t(7);
    for (std::size_t i = 0; i < blocked; i += 8)
        for (int k = 0; k < 8; ++k)
            lane[k] = v[i + k] > lane[k] ? v[i + k] : lane[k];
    std::uint32_t m = 0;
    for (std::size_t i = blocked; i < n; ++i)
        m = v[i] > m ? v[i] : m;
    for (std::uint32_t x : lane)
        m = x > m ? x : m;
    return m;
}

/** Signed volume (times 6) and first moment of a closed piece, accumulated per triangle. */
struct MassSums {
    double volume6 = 0;
    glm::dvec3 moment{0.0};
    void add(const glm::vec3& pa, const glm::vec3& pb, const glm::vec3& pc,
             const glm::dvec3& reference) {
        addRelative(glm::dvec3(pa) - reference, glm::dvec3(pb) - reference,
                    glm::dvec3(pc) - reference);
    }
    /** Corners relative to the reference. */
    [[gnu::always_inline]] void addRelative(const glm::dvec3& a, const glm::dvec3& b,
                                            const glm::dvec3& c) {
        const double v6 = glm::dot(a, glm::cross(b, c));
        volume6 += v6;
        moment += v6 * (a + b + c);
    }
};

glm::dvec3 normalOf(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
}

} // namespace

struct PlaneCutter::Scratch {
    std::vector<std::int8_t> side; // per point: -1 below, 0 on, +1 above
    std::vector<std::uint8_t> triangleCode;
    std::vector<std::uint32_t> special;
    std::vector<SpecialInfo> specialInfo;
    std::vector<SubTriangle> subTriangles;
    geometry::DisjointSets sets; // pieces: points joined by triangles, cut points and caps
    std::vector<CutPoint> cutPoints;
    std::vector<Segment> segments;
    std::vector<std::uint32_t> rootPiece;
    std::vector<std::uint32_t> pieceTriangles; // triangles of each piece (counted before writing)
    std::vector<MassSums> pieceMass;
    std::vector<glm::dvec3> relative; // per input vertex of a summed piece, set in the vertex pass
    std::vector<std::uint32_t> vertexRemap;
    std::vector<std::uint8_t> used; // per vertex, for meshes with unused vertices
    std::vector<std::uint32_t> degree;
    std::vector<std::uint32_t> stack;
    std::vector<std::uint32_t> outOffset, outSegments;
    std::vector<glm::dvec2> capPoints;
    std::vector<glm::uvec2> capSegments;
    std::vector<std::uint32_t> capPointCut; // cut point of each CDT point
    std::vector<std::pair<std::uint32_t, std::uint32_t>>
        capVertex;                    // (piece, vertex) per point and side
    std::vector<CutVertex> cutVertex; // per cut point and side
    FlatMap segmentOf, extraOf;
    // Dense lookups kept between cuts with every entry kNone; a cut sets few of them (its cut
    // points and special triangles) and resetLookups() puts those back.
    std::vector<std::uint32_t> edgeCut, pointCut, triangleSpecial;

    void prepareLookups(std::size_t edges, std::size_t points, std::size_t triangles) {
        if (edgeCut.size() < edges) edgeCut.resize(edges, kNone);
        if (pointCut.size() < points) pointCut.resize(points, kNone);
        if (triangleSpecial.size() < triangles) triangleSpecial.resize(triangles, kNone);
    }
    void resetLookups() {
        for (const CutPoint& c : cutPoints)
            (c.pointB == kNone ? pointCut[c.pointA] : edgeCut[c.edge]) = kNone;
        for (std::uint32_t t : special)
            triangleSpecial[t] = kNone;
    }
    CapTriangulator triangulator;
    CapTriangulator::Result cap;
};

PlaneCutter::PlaneCutter() : m_scratch(std::make_unique<Scratch>()) {}
PlaneCutter::~PlaneCutter() = default;
PlaneCutter::PlaneCutter(PlaneCutter&&) noexcept = default;
PlaneCutter& PlaneCutter::operator=(PlaneCutter&&) noexcept = default;

CutPlane CutPlane::fromWorld(const glm::dvec3& worldPoint, const glm::dvec3& worldNormal,
                             const glm::dmat4& objectToWorld) {
    // x_world = M x + t. n . x_world = d  <=>  (M^T n) . x = d - n . t: the normal maps by the
    // transpose of the linear part, the point by the inverse transform.
    glm::dmat3 linear(objectToWorld);
    CutPlane plane;
    plane.point = glm::dvec3(glm::inverse(objectToWorld) * glm::dvec4(worldPoint, 1.0));
    plane.normal = glm::transpose(linear) * worldNormal;
    return plane;
}

MassProperties computeMassProperties(const Mesh& mesh, const glm::dvec3& reference) {
    double volume6 = 0;
    glm::dvec3 moment(0.0);
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= n || i1 >= n || i2 >= n) continue;
        glm::dvec3 a = glm::dvec3(mesh.positions[i0]) - reference;
        glm::dvec3 b = glm::dvec3(mesh.positions[i1]) - reference;
        glm::dvec3 c = glm::dvec3(mesh.positions[i2]) - reference;
        double v6 = glm::dot(a, glm::cross(b, c));
        volume6 += v6;
        moment += v6 * (a + b + c);
    }
    MassProperties p;
    p.volume = volume6 / 6.0;
    p.centerOfMass = volume6 != 0 ? reference + moment / (4.0 * volume6) : reference;
    return p;
}

double windingNumber(const Mesh& mesh, const glm::dvec3& point) {
    // Van Oosterom-Strackee solid angle of each triangle, summed over 4 pi.
    double total = 0;
    const std::size_t n = mesh.positions.size();
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= n || i1 >= n || i2 >= n) continue;
        glm::dvec3 a = glm::dvec3(mesh.positions[i0]) - point;
        glm::dvec3 b = glm::dvec3(mesh.positions[i1]) - point;
        glm::dvec3 c = glm::dvec3(mesh.positions[i2]) - point;
        double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
        double numerator = glm::dot(a, glm::cross(b, c));
        double denominator =
            la * lb * lc + glm::dot(a, b) * lc + glm::dot(b, c) * la + glm::dot(c, a) * lb;
        if (numerator == 0 && denominator == 0) continue;
        total += 2.0 * std::atan2(numerator, denominator);
    }
    return total / (4.0 * 3.14159265358979323846);
}

namespace {

/** A right-handed frame of the plane: u x v = n, so counter-clockwise about n is counter-clockwise
 * in (u, v). */
void planeFrame(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v) {
    glm::dvec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                       ? glm::dvec3(1, 0, 0)
                   : std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0, 1, 0)
                                                    : glm::dvec3(0, 0, 1);
    u = glm::normalize(glm::cross(a, n));
    v = glm::cross(n, u);
}

std::string formatPoint(const glm::vec3& p) {
    std::ostringstream s;
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

void finishPieceProperties(CutPiece& piece, const glm::dvec3& reference) {
    MassProperties mp = computeMassProperties(piece.mesh, reference);
    piece.volume = mp.volume;
    piece.centerOfMass = mp.centerOfMass;
}

} // namespace

CutResult PlaneCutter::cut(const Mesh& mesh, const CutPlane& plane, const CutOptions& options) {
    return cut(mesh, mesh.topology(), plane, options);
}

CutResult PlaneCutter::cut(const Mesh& mesh, const Topology& topology, const CutPlane& plane,
                           const CutOptions& options) {
    return cutAttempt(mesh, topology, plane, options, 0);
}

CutResult PlaneCutter::cutAttempt(const Mesh& mesh, const Topology& topology, const CutPlane& plane,
                                  const CutOptions& options, int attempt) {
    Scratch& s = *m_scratch;
    // Whichever way the cut ends, the dense lookups go back to all kNone.
    struct LookupGuard {
        Scratch& s;
        ~LookupGuard() { s.resetLookups(); }
    } lookupGuard{s};
    CutResult result;
    auto fail = [&result](std::string message) {
        result.ok = false;
        result.error = std::move(message);
        return std::move(result);
    };

    // 0. Input checks (cheap ones only: this runs inside a frame).
    const std::size_t vertexCount = mesh.positions.size();
    const std::size_t triangleCount = mesh.triangleCount();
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
    auto checkTriangle = [&](std::size_t t) -> std::optional<std::string> {
        for (int k = 0; k < 3; ++k)
            if (mesh.indices[3 * t + k] >= vertexCount)
                return "a triangle refers to vertex " + std::to_string(mesh.indices[3 * t + k]) +
                       " of " + std::to_string(vertexCount);
        if (mesh.triangleSubmesh[t] >= mesh.submeshes.size())
            return std::string("a triangle refers to a missing submesh");
        return std::nullopt;
    };
    auto checkAllTriangles = [&]() -> std::optional<std::string> {
        if (maxOf(mesh.indices) < vertexCount &&
            maxOf(mesh.triangleSubmesh) < mesh.submeshes.size())
            return std::nullopt;
        for (std::size_t t = 0; t < triangleCount; ++t)
            if (auto problem = checkTriangle(t)) return problem;
        return std::nullopt;
    };
    if (topology.triangleCount() != triangleCount || topology.vertexPoint().size() != vertexCount)
        return fail("the topology was built for another mesh");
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
    const glm::dvec3 n = plane.normal / normalLength;
    const double offset = glm::dot(n, plane.point);
    result.inputClosed = topology.isClosed();

    // 1. Side of every welded point (its signed distance is recomputed where a cut needs it,
    //    by the same formula, rather than stored for every point).
    const std::size_t pointCount = topology.pointCount();
    s.side.resize(pointCount);
    const float maxAbs = topology.maxAbsCoordinate();
    const double tolerance =
        options.onPlaneTolerance >= 0 ? options.onPlaneTolerance : double(maxAbs) * 0x1p-20;
    const glm::vec3* pointPositions = pointCount ? &topology.pointPosition(0) : nullptr;
    auto distanceOf = [&](std::uint32_t p) {
        const glm::vec3& q = pointPositions[p];
        return n.x * double(q.x) + n.y * double(q.y) + n.z * double(q.z) - offset;
    };
    std::size_t above = 0, below = 0, on = 0, snapped = 0;
    {
        bool finite = true;
        std::int8_t* side = s.side.data();
        for (std::size_t p = 0; p < pointCount; ++p) {
            const glm::vec3& q = pointPositions[p];
            const double d = n.x * double(q.x) + n.y * double(q.y) + n.z * double(q.z) - offset;
            const int isAbove = d > tolerance, isBelow = d < -tolerance;
            side[p] = static_cast<std::int8_t>(isAbove - isBelow);
            above += isAbove;
            below += isBelow;
            snapped += (isAbove | isBelow | (d == 0)) ^ 1;
            finite &= d - d == 0; // false for inf and NaN
        }
        if (!finite)
            for (std::uint32_t p = 0; p < pointCount; ++p)
                if (!std::isfinite(distanceOf(p)))
                    return fail("vertex position " + formatPoint(pointPositions[p]) +
                                " is not finite");
        on = pointCount - above - below;
    }
    result.snappedPoints = static_cast<std::uint32_t>(snapped);

    auto wholeMesh = [&]() {
        if (auto problem = checkAllTriangles()) return fail(*problem);
        CutPiece piece;
        piece.mesh = mesh;
        piece.side = above > 0 ? CutSide::Above : CutSide::Below;
        piece.closed = result.inputClosed;
        finishPieceProperties(piece, plane.point);
        piece.mass = options.mass;
        piece.holdsFixedPoint = options.fixedPoint.has_value();
        piece.bounds = geometry::computeBounds(mesh);
        result.cut = false;
        result.pieces.clear();
        result.pieces.push_back(std::move(piece));
        return std::move(result);
    };
    if (on == 0 && (above == 0 || below == 0)) return wholeMesh();

    // 2. Triangles wholly on one side with no corner on the plane take the fast path: their
    //    points join one component. The rest ("special") are resolved below.
    s.sets.reset(pointCount);
    s.triangleCode.resize(triangleCount);
    s.special.clear();
    enum : std::uint8_t { kBelow = 0, kAbove = 1, kSpecial = 2, kSkip = 3 };
    // Triangles with a vertex index out of range are among the topology's degenerate ones (with
    // a point id kNone): refuse them before reading anything by those ids.
    for (std::uint32_t t : topology.degenerateTriangles())
        if (auto problem = checkTriangle(t)) return fail(*problem);
    const std::uint32_t* trianglePoints = topology.trianglePointIds().data();
    std::size_t fastTriangles[2] = {0, 0}; // below, above
    {
        const std::int8_t* side = s.side.data();
        std::uint8_t* code = s.triangleCode.data();
        std::uint32_t* parent = s.sets.parent.data();
        for (std::size_t t = 0; t < triangleCount; ++t) {
            const std::uint32_t px = trianglePoints[3 * t], py = trianglePoints[3 * t + 1],
                                pz = trianglePoints[3 * t + 2];
            if (px == py || py == pz || pz == px) {
                code[t] = kSkip;
                continue;
            }
            const int c0 = side[px], c1 = side[py], c2 = side[pz];
            if (c0 != 0 && c0 == c1 && c0 == c2) {
                code[t] = c0 > 0 ? kAbove : kBelow;
                ++fastTriangles[c0 > 0];
                // Usually all three corners already hang off one root.
                const std::uint32_t q = parent[px];
                if (q == parent[py] && q == parent[pz] && parent[q] == q) continue;
                std::uint32_t rx = s.sets.find(px), ry = s.sets.find(py), rz = s.sets.find(pz);
                if (rx != ry || rx != rz) {
                    std::uint32_t r =
                        std::min({rx, ry, rz}); // the smallest id roots: deterministic labels
                    s.sets.parent[rx] = r;
                    s.sets.parent[ry] = r;
                    s.sets.parent[rz] = r;
                }
            } else {
                code[t] = kSpecial;
                s.special.push_back(static_cast<std::uint32_t>(t));
            }
        }
    }

    // 3. Special triangles: split the crossing ones, record cut points and segments.
    s.specialInfo.assign(s.special.size(), SpecialInfo{});
    s.subTriangles.clear();
    s.cutPoints.clear();
    s.segments.clear();
    std::uint32_t planeNodes =
        0; // union-find nodes of triangles lying in the plane (after the points)
    for (std::size_t i = 0; i < s.special.size(); ++i)
        s.triangleSpecial[s.special[i]] = static_cast<std::uint32_t>(i);

    auto cutPointOfPoint = [&](std::uint32_t point, std::uint32_t vertex) {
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
    };
    // The crossing of the edge between points p and q; positions depend only on the points (in
    // id order), so both triangles of the edge get bit-identical positions.
    auto cutPointOfEdge = [&](std::uint32_t p, std::uint32_t q, std::uint32_t vp, std::uint32_t vq,
                              std::uint32_t edge) {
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
            c.vertexA = vp;
            c.vertexB = vq;
            c.vertexT = static_cast<float>(c.t);
            s.cutPoints.push_back(c);
        }
        return id;
    };
    // The corner for the new vertex on the edge between render vertices va (point pa) and vb.
    auto edgeCorner = [&](std::uint32_t cut, std::uint32_t pa, std::uint32_t va, std::uint32_t vb) {
        const CutPoint& c = s.cutPoints[cut];
        return c.pointA == pa ? Corner{cut, va, vb} : Corner{cut, vb, va};
    };
    auto plainCorner = [](std::uint32_t v) { return Corner{kNone, v, v}; };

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
        auto sideOf = [](int cls) { return cls > 0 ? CutSide::Above : CutSide::Below; };
        if (onCorner >= 0) {
            // (on, x, -x): A on the plane, B and C on opposite sides; X where BC crosses.
            const int a = onCorner, b = (a + 1) % 3, cc = (a + 2) % 3;
            std::uint32_t x = cutPointOfEdge(p[b], p[cc], v[b], v[cc], topology.triangleEdge(t, b));
            std::uint32_t aCut = cutPointOfPoint(p[a], v[a]);
            Corner cx = edgeCorner(x, p[b], v[b], v[cc]);
            SubTriangle s1{t, p[b], sideOf(c[b]), {plainCorner(v[a]), plainCorner(v[b]), cx}};
            SubTriangle s2{t, p[cc], sideOf(c[cc]), {plainCorner(v[a]), cx, plainCorner(v[cc])}};
            s.subTriangles.push_back(s1);
            s.subTriangles.push_back(s2);
            info.subCount = 2;
            // The cap runs against the piece below: (A, B, X) below runs X -> A, (A, X, C) below
            // runs A -> X.
            if (c[b] < 0)
                s.segments.push_back({aCut, x, p[b], p[cc], t});
            else
                s.segments.push_back({x, aCut, p[cc], p[b], t});
        } else {
            // A alone on its side; X on AB, Y on CA; the quad X B C Y on the other side.
            int a = 0;
            for (int k = 0; k < 3; ++k)
                if (c[k] != c[(k + 1) % 3] && c[k] != c[(k + 2) % 3]) a = k;
            const int b = (a + 1) % 3, cc = (a + 2) % 3;
            std::uint32_t x = cutPointOfEdge(p[a], p[b], v[a], v[b], topology.triangleEdge(t, a));
            std::uint32_t y =
                cutPointOfEdge(p[cc], p[a], v[cc], v[a], topology.triangleEdge(t, cc));
            Corner cx = edgeCorner(x, p[a], v[a], v[b]);
            Corner cy = edgeCorner(y, p[a], v[a], v[cc]);
            s.sets.unite(p[b], p[cc]);
            const CutSide lone = sideOf(c[a]), other = sideOf(c[b]);
            s.subTriangles.push_back({t, p[a], lone, {plainCorner(v[a]), cx, cy}});
            // Split the quad along its shorter diagonal (deterministic, better shaped).
            glm::dvec3 px(s.cutPoints[x].position), py(s.cutPoints[y].position);
            glm::dvec3 pb(topology.pointPosition(p[b])), pc(topology.pointPosition(p[cc]));
            if (glm::dot(px - pc, px - pc) <= glm::dot(pb - py, pb - py)) {
                s.subTriangles.push_back(
                    {t, p[b], other, {cx, plainCorner(v[b]), plainCorner(v[cc])}});
                s.subTriangles.push_back({t, p[b], other, {cx, plainCorner(v[cc]), cy}});
            } else {
                s.subTriangles.push_back({t, p[b], other, {cx, plainCorner(v[b]), cy}});
                s.subTriangles.push_back(
                    {t, p[b], other, {cy, plainCorner(v[b]), plainCorner(v[cc])}});
            }
            info.subCount = 3;
            // (A, X, Y) runs X -> Y, the quad Y -> X; the cap runs against the one below.
            if (c[a] < 0)
                s.segments.push_back({y, x, p[a], p[b], t});
            else
                s.segments.push_back({x, y, p[b], p[a], t});
        }
    }
    s.sets.grow(pointCount + planeNodes);

    // Edges with both ends on the plane: they join their two triangles when both are on one
    // side, and are cut segments when the sides differ.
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
            if (e == Topology::kNone || topology.edgeTriangleCount(e) != 2) continue;
            std::uint32_t other = topology.oppositeTriangle(e, t);
            if (other == Topology::kNone) continue;
            std::uint32_t j = s.triangleSpecial[other];
            if (j == kNone || s.specialInfo[j].split) continue;
            const SpecialInfo& otherInfo = s.specialInfo[j];
            if (otherInfo.side == info.side) {
                if (t < other) s.sets.unite(info.rep, otherInfo.rep);
                // Both faces on one side with a corner off the plane: if the solid also fills the
                // other side at this edge (a concave edge touching the plane), the pieces on this
                // side would meet along the edge only. Such a plane is moved (below).
                if (t < other && info.rep < pointCount && otherInfo.rep < pointCount) {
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
                    const bool convex =
                        glm::dot(n1, glm::dvec3(topology.pointPosition(c2)) - e0) < 0;
                    const glm::dvec3 across = info.side == CutSide::Above ? -n : n;
                    const bool behind1 = glm::dot(n1, across) < 0,
                               behind2 = glm::dot(n2, across) < 0;
                    if (convex ? (behind1 && behind2) : (behind1 || behind2)) touchingEdge = true;
                }
            } else if (info.side == CutSide::Below) {
                std::uint32_t a = cutPointOfPoint(p0, mesh.indices[3 * t + k]);
                std::uint32_t b = cutPointOfPoint(p1, mesh.indices[3 * t + (k + 1) % 3]);
                s.segments.push_back({b, a, info.rep, otherInfo.rep, t});
            }
        }
    }

    if (touchingEdge && attempt < 4) {
        s.resetLookups(); // the next attempt reuses them
        const double step =
            std::max({tolerance, double(maxAbs) * 0x1p-20, 1e-30}) * (2.5 + 3.0 * attempt);
        CutPlane moved = plane;
        moved.point += n * step;
        CutResult again = cutAttempt(mesh, topology, moved, options, attempt + 1);
        if (attempt == 0 && again.ok) {
            std::ostringstream note;
            note << "the plane touched a concave edge and was moved along its normal by "
                 << step * (attempt + 1) << " or more";
            again.notes.push_back(note.str());
        }
        return again;
    }
    if (s.segments.empty()) return wholeMesh(); // only touched: nothing is cut
    result.cut = true;

    // 4. Cut loops. Chains that end on an open boundary cannot close; peel them off.
    const std::size_t cutCount = s.cutPoints.size();
    s.degree.assign(cutCount, 0);
    for (const Segment& g : s.segments) {
        ++s.degree[g.from];
        ++s.degree[g.to];
    }
    {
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
    }

    for (std::uint32_t c = 0; c < cutCount; ++c)
        result.pinchPoints += s.degree[c] > 2;

    // 2D frame of the plane, positions of the cut points in it.
    glm::dvec3 u, v;
    planeFrame(n, u, v);
    s.capPoints.clear();
    s.capPointCut.clear();
    s.capSegments.clear();
    for (Segment& g : s.segments) {
        if (!g.alive) continue;
        for (std::uint32_t c : {g.from, g.to}) {
            CutPoint& cp = s.cutPoints[c];
            if (cp.capIndex != kNone) continue;
            glm::dvec3 rel = glm::dvec3(cp.position) - plane.point;
            cp.plane2d = {glm::dot(rel, u), glm::dot(rel, v)};
            cp.capIndex = static_cast<std::uint32_t>(s.capPoints.size());
            s.capPoints.push_back(cp.plane2d);
            s.capPointCut.push_back(c);
        }
        s.capSegments.emplace_back(s.cutPoints[g.from].capIndex, s.cutPoints[g.to].capIndex);
    }

    // Loops (directed, as the cap below runs): counted, holes told by their clockwise turn.
    {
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

    // 5. The cap: one constrained Delaunay triangulation for both sides.
    s.triangulator.triangulate(s.capPoints, s.capSegments, s.cap);
    bool capOk = s.cap.ok;
    if (!capOk) result.notes.push_back("the cut surface was not capped: " + s.cap.problem);
    std::vector<std::uint32_t> regionBelow(s.cap.regionCount, kNone),
        regionAbove(s.cap.regionCount, kNone), regionSubmesh(s.cap.regionCount, 0);
    if (capOk) {
        // Join the components that one cap region closes (the shells of a hollow box).
        s.segmentOf.reset(s.capSegments.size());
        for (std::uint32_t g = 0; g < s.capSegments.size(); ++g) {
            glm::uvec2 k = s.capSegments[g];
            s.segmentOf.insert({std::min(k.x, k.y), std::max(k.x, k.y)}, g);
        }
        std::vector<std::uint32_t> aliveSegments;
        for (std::uint32_t g = 0; g < s.segments.size(); ++g)
            if (s.segments[g].alive) aliveSegments.push_back(g);
        for (std::size_t f = 0; f < s.cap.triangles.size(); ++f) {
            const glm::uvec3 tri = s.cap.triangles[f];
            const std::uint32_t corners[3] = {tri.x, tri.y, tri.z};
            const std::uint32_t r = s.cap.triangleRegion[f];
            for (int k = 0; k < 3; ++k) {
                if (!(s.cap.constrainedSides[f] & (1u << k))) continue;
                std::uint32_t a = corners[k], b = corners[(k + 1) % 3];
                std::uint32_t g = s.segmentOf.find({std::min(a, b), std::max(a, b)});
                if (g == kNone) continue;
                const Segment& seg = s.segments[aliveSegments[g]];
                if (regionBelow[r] == kNone) {
                    regionBelow[r] = seg.belowRep;
                    regionAbove[r] = seg.aboveRep;
                    regionSubmesh[r] = mesh.triangleSubmesh[seg.triangle];
                } else {
                    s.sets.unite(regionBelow[r], seg.belowRep);
                    s.sets.unite(regionAbove[r], seg.aboveRep);
                }
            }
        }
        for (std::uint32_t r = 0; r < s.cap.regionCount; ++r)
            if (regionBelow[r] == kNone) {
                capOk = false;
                result.notes.push_back(
                    "a cap region has no boundary segment; the cut surface was not capped");
            }
    }
    if (result.openChains) {
        result.notes.push_back("the mesh is open: " + std::to_string(result.openChains) +
                               " cut chain(s) end on its boundary and were not capped");
    }

    // 6. Pieces: components in the order of their first input vertex, written in one pass.
    std::vector<PieceBuild> builds;
    // Every union is done: label each node with its root once, so the pass below looks labels
    // up instead of walking the forest.
    s.sets.flatten();
    const std::uint32_t* label = s.sets.parent.data();
    s.rootPiece.assign(s.sets.parent.size(), kNone);
    // Triangles per side bound those of each piece on it (exact when a side is one piece, the
    // usual case). The first piece on a side gets that bound up front, so the usual case writes
    // without growing; later pieces on the side start small and grow geometrically (a side
    // bound for each of many pieces would be quadratic in memory and zero fill).
    std::size_t sideTriangles[2] = {fastTriangles[0], fastTriangles[1]};
    for (const SubTriangle& sub : s.subTriangles)
        ++sideTriangles[sub.side == CutSide::Above];
    const std::size_t capTriangleCount = capOk ? s.cap.triangles.size() : 0;
    s.pieceMass.clear();
    bool sideHasPiece[2] = {false, false};
    // The first piece on the side with more triangles (usually the larger half) does not sum its
    // uncut triangles: they are the input's sums (kept by the topology) less those of every other
    // uncut triangle and of the triangles that were split. That needs the input's sums moved to
    // this cut's reference, exact for a closed, consistently oriented surface only.
    const bool deriveOnePiece = result.inputClosed && topology.isConsistentlyOriented();
    const bool derivedSide = sideTriangles[1] > sideTriangles[0];
    std::uint32_t derivedPiece = kNone;
    auto pieceOfNode = [&](std::uint32_t node, CutSide side) {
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
    };

    // Input vertices off the plane belong to exactly one piece (that of their point) and are
    // numbered there in input order, in one pass over the vertices; vertices that no
    // non-degenerate triangle uses belong to none. Vertices made for a piece (on-plane input
    // vertices, edge crossings, cap vertices) come after them: their indices are written as
    // kExtraBit | n and resolved once the piece's input vertices are all known.
    constexpr std::uint32_t kExtraBit = 0x80000000u;
    if (vertexCount >= kExtraBit) return fail("the mesh has too many vertices to cut");
    s.vertexRemap.resize(vertexCount);
    std::uint32_t* remap = s.vertexRemap.data();
    // Each input vertex's position relative to the mass reference (the plane's point), in
    // double, converted once (for the vertices of pieces that sum their uncut triangles).
    const glm::dvec3 massReference = plane.point;
    if (s.relative.size() < vertexCount) s.relative.resize(vertexCount);
    glm::dvec3* relative = s.relative.data();
    {
        const std::uint32_t* vertexPoint = topology.vertexPoint().data();
        const std::int8_t* side = s.side.data();
        const glm::vec3* position = mesh.positions.data();
        const std::uint8_t* used = nullptr;
        if (!topology.everyVertexUsed()) {
            s.used.assign(vertexCount, 0);
            for (std::size_t t = 0; t < triangleCount; ++t)
                if (s.triangleCode[t] != kSkip)
                    for (int k = 0; k < 3; ++k)
                        s.used[mesh.indices[3 * t + k]] = 1;
            used = s.used.data();
        }
        std::uint32_t listPiece = kNone; // the piece `list` belongs to
        IdList* list = nullptr;
        for (std::size_t v = 0; v < vertexCount; ++v) {
            const std::uint32_t p = vertexPoint[v];
            const int sd = side[p];
            if (sd == 0 || (used && !used[v])) {
                remap[v] = kNone;
                continue;
            }
            std::uint32_t piece = s.rootPiece[label[p]];
            if (piece == kNone || piece != listPiece) {
                if (piece == kNone) // a new piece (moves the others)
                    piece = pieceOfNode(p, sd > 0 ? CutSide::Above : CutSide::Below);
                list = &builds[piece].sourceVertices;
                listPiece = piece;
            }
            remap[v] = list->size();
            list->push_back(static_cast<std::uint32_t>(v));
            if (piece != derivedPiece) relative[v] = glm::dvec3(position[v]) - massReference;
        }
    }
    // A side with one piece holding input vertices: every uncut triangle on it is in that piece.
    std::uint32_t onlyPiece[2] = {kNone, kNone};
    {
        std::uint32_t count[2] = {0, 0};
        for (std::uint32_t i = 0; i < builds.size(); ++i) {
            const int k = builds[i].side == CutSide::Above;
            if (count[k]++ == 0) onlyPiece[k] = i;
        }
        for (int k = 0; k < 2; ++k)
            if (count[k] != 1) onlyPiece[k] = kNone;
    }
    s.extraOf.reset(s.cutPoints.size() + 64);
    s.cutVertex.assign(2 * s.cutPoints.size(), CutVertex{});
    enum : std::uint32_t { kExtraCopy = 0x40000000u, kExtraCap = 0x80000000u };
    auto newExtraVertex = [&](std::uint32_t piece, const VertexRecipe& recipe) {
        PieceBuild& b = builds[piece];
        b.extraVertices.push_back(recipe);
        return kExtraBit | static_cast<std::uint32_t>(b.extraVertices.size() - 1);
    };
    auto extraVertex = [&](std::uint32_t piece, const VertexRecipe& recipe, FlatMap::Key key) {
        PieceBuild& b = builds[piece];
        std::uint32_t index = kExtraBit | static_cast<std::uint32_t>(b.extraVertices.size());
        auto [value, inserted] = s.extraOf.insert(key, index);
        if (inserted) b.extraVertices.push_back(recipe);
        return value;
    };
    auto cornerIndex = [&](std::uint32_t piece, const Corner& corner) -> std::uint32_t {
        if (corner.cutPoint == kNone) {
            const std::uint32_t r = remap[corner.a];
            if (r != kNone) return r; // off the plane: its point is in this sub-triangle's piece
            return extraVertex(piece, {VertexRecipe::Copy, corner.a, corner.a, 0.0f, kNone},
                               {kExtraCopy | piece, corner.a, 0, 0});
        }
        // The crossing's vertex on this side: by cut point (a hash lookup only for a second
        // render vertex pair, at a UV seam, or a second piece, where loops touch).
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
    };

    // Triangles in input order (the split parts where their triangle was), with each piece's
    // volume and moment summed on the way (relative to the plane's point, as
    // computeMassProperties would sum the finished mesh: the figures match it up to rounding).
    std::vector<std::uint32_t> subPiece(s.subTriangles.size());
    MassSums otherUncut; // uncut triangles outside the derived piece
    MassSums splitInput; // the input triangles that were split, as they were
    {
        std::size_t next = 0;
        const std::uint32_t* idx = mesh.indices.data();
        const glm::vec3* position = mesh.positions.data();
        const std::size_t submeshCount = mesh.submeshes.size();
        const std::uint32_t* vertexPoint = topology.vertexPoint().data();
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
        auto cornerPosition = [&](const Corner& c) -> const glm::vec3& {
            return c.cutPoint == kNone ? position[c.a] : s.cutPoints[c.cutPoint].position;
        };
        const std::uint8_t* codes = s.triangleCode.data();
        const std::uint32_t* triangleSubmesh = mesh.triangleSubmesh.data();
        // A run of uncut triangles of a side's only piece, from u on: no piece lookups, and no
        // room checks (the side's first piece has room for all of the side's triangles). Stops
        // at the run's end or at a triangle with an index out of range; returns where.
        auto uncutRun = [&]<bool kSums>(std::size_t u, std::uint8_t runCode) {
            std::uint32_t w = runWritten;
            for (; u < triangleCount && codes[u] == runCode; ++u) {
                const std::uint32_t v0 = idx[3 * u], v1 = idx[3 * u + 1], v2 = idx[3 * u + 2];
                const std::uint32_t submesh = triangleSubmesh[u];
                if ((v0 >= vertexCount) | (v1 >= vertexCount) | (v2 >= vertexCount) |
                    (submesh >= submeshCount))
                    break;
                std::uint32_t* dst = runIndices + 3 * w;
                dst[0] = remap[v0];
                dst[1] = remap[v1];
                dst[2] = remap[v2];
                runSubmesh[w++] = submesh;
                if constexpr (kSums)
                    (u & 1 ? runMassOdd : runMass)
                        .addRelative(relative[v0], relative[v1], relative[v2]);
            }
            runWritten = w;
            return u;
        };
        for (std::size_t t = 0; t < triangleCount; ++t) {
            const std::uint8_t code = codes[t];
            if (code == kSkip) continue;
            if (code != kSpecial && onlyPiece[code] != kNone) {
                if (onlyPiece[code] != runPiece) flush(onlyPiece[code]);
                const std::size_t end = runSums ? uncutRun.template operator()<true>(t, code)
                                                : uncutRun.template operator()<false>(t, code);
                if (end < triangleCount && codes[end] == code) return fail(*checkTriangle(end));
                t = end - 1;
                continue;
            }
            if (code != kSpecial) {
                const std::uint32_t v0 = idx[3 * t], v1 = idx[3 * t + 1], v2 = idx[3 * t + 2];
                const std::uint32_t submesh = triangleSubmesh[t];
                if ((v0 >= vertexCount) | (v1 >= vertexCount) | (v2 >= vertexCount) |
                    (submesh >= submeshCount))
                    return fail(*checkTriangle(t));
                // One of several pieces on the side: by the first corner's point.
                const std::uint32_t piece = s.rootPiece[label[vertexPoint[v0]]];
                if (piece != runPiece) flush(piece);
                if (runWritten == runCapacity) {
                    run->written = runWritten;
                    run->reserveOne();
                    runIndices = run->indices.data();
                    runSubmesh = run->triangleSubmesh.data();
                    runCapacity = run->capacity;
                }
                std::uint32_t* dst = runIndices + 3 * runWritten;
                dst[0] = remap[v0];
                dst[1] = remap[v1];
                dst[2] = remap[v2];
                runSubmesh[runWritten++] = submesh;
                if (runSums)
                    (t & 1 ? runMassOdd : runMass)
                        .addRelative(relative[v0], relative[v1], relative[v2]);
            } else {
                const SpecialInfo& info = s.specialInfo[next++];
                splitInput.add(position[idx[3 * t]], position[idx[3 * t + 1]],
                               position[idx[3 * t + 2]], massReference);
                for (std::uint32_t k = info.firstSub; k < info.firstSub + info.subCount; ++k) {
                    const SubTriangle& sub = s.subTriangles[k];
                    flush(kNone); // the sub-triangle's piece writes directly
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
                    s.pieceMass[piece].add(cornerPosition(sub.corners[0]),
                                           cornerPosition(sub.corners[1]),
                                           cornerPosition(sub.corners[2]), massReference);
                }
            }
        }
        flush(kNone);
    }
    for (PieceBuild& b : builds)
        b.triangleCount = b.written + static_cast<std::uint32_t>(capTriangleCount);

    // Cap UVs: the whole cut surface scaled uniformly into the UV region, lower-left aligned.
    glm::dvec2 capMin(std::numeric_limits<double>::infinity()),
        capMax(-std::numeric_limits<double>::infinity());
    for (const glm::dvec2& q : s.capPoints) {
        capMin = glm::min(capMin, q);
        capMax = glm::max(capMax, q);
    }
    const glm::dvec2 regionMin(options.capUvRegion.min), regionMax(options.capUvRegion.max);
    const glm::dvec2 regionSize = glm::max(regionMax - regionMin, glm::dvec2(0.0));
    const glm::dvec2 capSize = capMax - capMin;
    double uvScale = 0;
    if (capSize.x > 0 || capSize.y > 0)
        uvScale = std::min(
            capSize.x > 0 ? regionSize.x / capSize.x : std::numeric_limits<double>::infinity(),
            capSize.y > 0 ? regionSize.y / capSize.y : std::numeric_limits<double>::infinity());
    auto capUv = [&](const CutPoint& c) {
        glm::dvec2 q = regionMin + (c.plane2d - capMin) * uvScale;
        return glm::vec2(glm::clamp(q, regionMin, regionMax));
    };

    // Cap triangles, mirrored: counter-clockwise about +n for the piece below, reversed above.
    if (capOk) {
        // Each cap point's vertex on each side, by cap point (a hash lookup only where a point
        // is in caps of two pieces on one side: where loops touch).
        s.capVertex.assign(2 * s.capPoints.size(), {kNone, 0});
        auto capVertex = [&](std::uint32_t piece, CutSide side, std::uint32_t capIndex,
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
        };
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
                    builds[subPiece[k]].open = true;
            }
    }
    for (const Segment& g : s.segments)
        if (!g.alive || !capOk) {
            for (std::uint32_t rep : {g.belowRep, g.aboveRep}) {
                std::uint32_t piece = s.rootPiece[label[rep]];
                if (piece != kNone) builds[piece].open = true;
            }
        }

    // Made vertices come after the piece's input vertices.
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

    // The derived piece's uncut triangles: the input's sums, moved to this cut's reference, less
    // the other uncut and the split triangles'. Its split parts and cap were summed as they were
    // written (with the rounded crossing points: the pieces' figures are those of their meshes).
    if (derivedPiece != kNone) {
        const Topology::VolumeSums& input = topology.volumeSums();
        MassSums& m = s.pieceMass[derivedPiece];
        m.volume6 += input.volume6 - otherUncut.volume6 - splitInput.volume6;
        m.moment += input.moment + 4.0 * input.volume6 * (input.reference - massReference) -
                    otherUncut.moment - splitInput.moment;
    }

    // 7. Assemble the meshes.
    const glm::vec3 capNormal(n);
    const glm::vec4 capTangent(glm::vec3(u), 1.0f);
    result.pieces.resize(builds.size());
    for (std::size_t pi = 0; pi < builds.size(); ++pi) {
        PieceBuild& b = builds[pi];
        CutPiece& piece = result.pieces[pi];
        Mesh& out = piece.mesh;
        piece.side = b.side;
        const std::size_t base = b.sourceVertices.size();
        const std::size_t count = base + b.extraVertices.size();
        const bool below = b.side == CutSide::Below;
        // Each array is built in place (no zero fill before the copy).
        auto gather = [&](auto& dst, const auto& src, auto&& make) {
            if (src.empty()) return;
            using T = typename std::decay_t<decltype(src)>::value_type;
            dst.reserve(count);
            const std::uint32_t* from = b.sourceVertices.data();
            dst.assign(GatherIterator<T>{src.data(), from},
                       GatherIterator<T>{src.data(), from + base});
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
            auto extend = [](glm::vec3 & l, glm::vec3 & h, const glm::vec3& q)
                __attribute__((always_inline)) {
                l.x = q.x < l.x ? q.x : l.x, l.y = q.y < l.y ? q.y : l.y,
                l.z = q.z < l.z ? q.z : l.z;
                h.x = q.x > h.x ? q.x : h.x, h.y = q.y > h.y ? q.y : h.y,
                h.z = q.z > h.z ? q.z : h.z;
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
                return below ? capTangent : glm::vec4(glm::vec3(u), -1.0f);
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

        piece.bounds = {lo, hi};
        piece.closed = !b.open;
        piece.capTriangleCount = b.capTriangles;
        piece.hasCap = b.capTriangles > 0;
        const MassSums& mass = s.pieceMass[pi];
        piece.volume = mass.volume6 / 6.0;
        piece.centerOfMass =
            mass.volume6 != 0 ? massReference + mass.moment / (4.0 * mass.volume6) : massReference;
        if (piece.hasCap) {
            double area = 0;
            glm::dvec3 centre(0.0);
            const std::size_t first = out.triangleCount() - b.capTriangles;
            for (std::size_t t = first; t < out.triangleCount(); ++t) {
                glm::dvec3 a(out.positions[out.indices[3 * t]]),
                    bb(out.positions[out.indices[3 * t + 1]]),
                    c(out.positions[out.indices[3 * t + 2]]);
                double ar = 0.5 * glm::length(glm::cross(bb - a, c - a));
                area += ar;
                centre += ar * (a + bb + c) / 3.0;
            }
            piece.capArea = area;
            piece.capCenter =
                area > 0 ? centre / area : glm::dvec3(out.positions[out.indices[3 * first]]);
        }
    }

    // A closed shell with negative volume is a cavity (the inside of a hollow box the plane
    // missed): it belongs to the piece around it, not to a piece of its own.
    if (result.inputClosed) {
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
            CutPiece& host = result.pieces[best];
            Mesh& into = host.mesh;
            const Mesh& from = cavity.mesh;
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
            cavity.mesh = Mesh{};
            cavity.volume = 0;
        }
        std::erase_if(result.pieces, [](const CutPiece& p) { return p.mesh.positions.empty(); });
    }

    // 8. Order (above first, each side by descending volume), mass shares, the fixed point.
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

    if (options.fixedPoint) {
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
    return result;
}

} // namespace kage::cutting
