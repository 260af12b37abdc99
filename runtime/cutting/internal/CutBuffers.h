#pragma once

// Internal to kage_cutting (included by PlaneCutter.cpp only, through CutJob.h): the flat
// buffers and small types of one plane cut, and the scratch a PlaneCutter keeps between cuts.

#include "runtime/cutting/CapTriangulator.h"
#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/DisjointSets.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <compare>
#include <cstring>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace kage::cutting::detail {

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
    bool dropped = false; // degenerate once cut points are welded (CutJob::weldCutPoints)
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
inline std::uint32_t maxOf(const std::vector<std::uint32_t>& values) {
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

inline glm::dvec3 normalOf(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
}

/** How the triangle pass files each input triangle. */
enum TriangleCode : std::uint8_t {
    kBelow = 0,   // wholly below, no corner on the plane (uncut)
    kAbove = 1,   // wholly above, no corner on the plane (uncut)
    kSpecial = 2, // crossing, touching or lying in the plane: resolved one by one
    kSkip = 3,    // degenerate (corners welding to fewer than three points): dropped
};

/** A piece's made vertices (on-plane copies, edge crossings, cap vertices) are written as
 *  kExtraBit | n until the piece's input vertices are all numbered. */
constexpr std::uint32_t kExtraBit = 0x80000000u;
/** Tags of FlatMap keys of made vertices, keeping copies and cap vertices apart from crossings
 *  (whose keys start with the piece id). */
constexpr std::uint32_t kExtraCopy = 0x40000000u, kExtraCap = 0x80000000u;

/** A right-handed frame of the plane: u x v = n, so counter-clockwise about n is counter-clockwise
 * in (u, v). */
inline void planeFrame(const glm::dvec3& n, glm::dvec3& u, glm::dvec3& v) {
    glm::dvec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                       ? glm::dvec3(1, 0, 0)
                   : std::abs(n.y) <= std::abs(n.z) ? glm::dvec3(0, 1, 0)
                                                    : glm::dvec3(0, 0, 1);
    u = glm::normalize(glm::cross(a, n));
    v = glm::cross(n, u);
}

/** A position's bits as geometry::Topology welds them (-0 and +0 alike). */
inline glm::uvec3 positionBits(const glm::vec3& p) {
    std::uint32_t b[3];
    std::memcpy(b, &p, sizeof b);
    for (std::uint32_t& x : b)
        x = x == 0x80000000u ? 0 : x;
    return {b[0], b[1], b[2]};
}

inline bool sameFloatPosition(const glm::vec3& a, const glm::vec3& b) {
    return positionBits(a) == positionBits(b);
}

inline std::string formatPoint(const glm::vec3& p) {
    std::ostringstream s;
    s << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    return s.str();
}

inline void finishPieceProperties(CutPiece& piece, const glm::dvec3& reference) {
    MassProperties mp = computeMassProperties(piece.mesh, reference);
    piece.volume = mp.volume;
    piece.centerOfMass = mp.centerOfMass;
}

/** What a PlaneCutter keeps between cuts, so a reused cutter does not allocate for its passes. */
struct CutScratch {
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
    FlatMap segmentOf, extraOf, weldOf;
    std::vector<std::uint32_t> cutRep; // per cut point: the one it welds to (when any weld)
    // Points treated as on the plane because an edge crossing rounded onto them: found by one
    // attempt of a cut (crossedOnto), applied by the next ones (forcedOnPlane).
    std::vector<std::uint32_t> crossedOnto, forcedOnPlane;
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
    std::vector<std::uint32_t> aliveSegments; // the segments given to the cap, in its order
    // Layers of a cap of nested shells facing one way (CutJob::layerCap).
    CapTriangulator::Result layerCap;
    std::vector<glm::dvec2> layerPoints;
    std::vector<glm::uvec2> layerSegments;
    std::vector<std::uint32_t> layerIndex, layerGlobal;
};

} // namespace kage::cutting::detail
