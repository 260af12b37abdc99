// The cap CDT. One of the two translation units that include CGAL (the other is ReferenceClip.cpp).

#include "runtime/cutting/CapTriangulator.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <limits>
#include <utility>

namespace kage::cutting {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct VertexInfo {
    std::uint32_t index = kNone; // kNone: a point CGAL made where two segments cross
};

constexpr int kUnset = std::numeric_limits<int>::min();

struct FaceInfo {
    int nestingLevel = -1;
    std::uint32_t region = kNone;
    int winding = kUnset;
    // flow[i]: this face's winding number less that of its neighbour i (the net number of
    // segments along edge i with this face on their left).
    std::int8_t flow[3] = {0, 0, 0};
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using FaceBaseInfo = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceBaseInfo>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: crossing segments are split (and reported) instead of throwing.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Point = Cdt::Point;
using FaceHandle = Cdt::Face_handle;

} // namespace

struct CapTriangulator::Impl {
    Cdt cdt;
    std::vector<Point> input;
    std::vector<std::size_t> order;
    std::vector<Cdt::Vertex_handle> handles;
    std::vector<FaceHandle> queue;
    std::vector<Cdt::Edge> border;
    std::vector<std::uint32_t> next; // per point: the end of its one outgoing segment, or kNone

    /** Floods the faces reachable from `start` without crossing a segment with `level`. */
    void flood(FaceHandle start, int level, std::uint32_t region) {
        queue.clear();
        queue.push_back(start);
        while (!queue.empty()) {
            FaceHandle f = queue.back();
            queue.pop_back();
            if (f->info().nestingLevel != -1) continue;
            f->info().nestingLevel = level;
            f->info().region = region;
            for (int i = 0; i < 3; ++i) {
                FaceHandle n = f->neighbor(i);
                if (n->info().nestingLevel != -1) continue;
                if (cdt.is_constrained(Cdt::Edge(f, i)))
                    border.push_back(Cdt::Edge(f, i));
                else
                    queue.push_back(n);
            }
        }
    }

    /** Winding numbers of every face from the infinite one (0); false when two paths to a
     *  face disagree. Across a segment the winding steps by the edge's flow: from `next` (each
     *  point's one outgoing segment) when `simple`, else from the faces' `flow`. */
    bool windings(bool simple) {
        queue.clear();
        cdt.infinite_face()->info().winding = 0;
        queue.push_back(cdt.infinite_face());
        bool consistent = true;
        while (!queue.empty()) {
            FaceHandle f = queue.back();
            queue.pop_back();
            for (int i = 0; i < 3; ++i) {
                FaceHandle n = f->neighbor(i);
                int flow = f->info().flow[i];
                if (simple && f->is_constrained(i)) {
                    // f is on the left of u -> v.
                    const std::uint32_t u = f->vertex(Cdt::ccw(i))->info().index;
                    const std::uint32_t v = f->vertex(Cdt::cw(i))->info().index;
                    flow = int(next[u] == v) - int(next[v] == u);
                }
                const int w = f->info().winding - flow;
                if (n->info().winding == kUnset) {
                    n->info().winding = w;
                    queue.push_back(n);
                } else if (n->info().winding != w) {
                    consistent = false;
                }
            }
        }
        return consistent;
    }

    /** Connected sets of cap faces (not crossing a segment) numbered as regions. */
    std::uint32_t regions(bool (*isCap)(const FaceInfo&)) {
        std::uint32_t count = 0;
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
            if (!isCap(f->info()) || f->info().region != kNone) continue;
            queue.clear();
            queue.push_back(f);
            f->info().region = count;
            while (!queue.empty()) {
                FaceHandle g = queue.back();
                queue.pop_back();
                for (int i = 0; i < 3; ++i) {
                    FaceHandle n = g->neighbor(i);
                    if (cdt.is_infinite(n) || n->info().region != kNone || !isCap(n->info()) ||
                        cdt.is_constrained(Cdt::Edge(g, i)))
                        continue;
                    n->info().region = count;
                    queue.push_back(n);
                }
            }
            ++count;
        }
        return count;
    }
};

CapTriangulator::CapTriangulator() : m_impl(std::make_unique<Impl>()) {}
CapTriangulator::~CapTriangulator() = default;
CapTriangulator::CapTriangulator(CapTriangulator&&) noexcept = default;
CapTriangulator& CapTriangulator::operator=(CapTriangulator&&) noexcept = default;

void CapTriangulator::triangulate(std::span<const glm::dvec2> points,
                                  std::span<const glm::uvec2> segments, Result& result,
                                  FillRule rule) {
    result.triangles.clear();
    result.triangleRegion.clear();
    result.constrainedSides.clear();
    result.regionCount = 0;
    result.segmentWinding.assign(segments.size(), 0);
    result.minWinding = result.maxWinding = 0;
    result.ok = true;
    result.problem.clear();
    result.hasProblemPoint = false;
    if (points.empty() || segments.empty()) return;

    Impl& m = *m_impl;
    m.cdt.clear();
    // Points in a spatial order (Hilbert curve, split at the middle of each box: cheaper than
    // the median split of the range insertion and as good for points along curves), each
    // located from the one before.
    m.order.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        m.order[i] = i;
    using SortTraits =
        CGAL::Spatial_sort_traits_adapter_2<Kernel, CGAL::Pointer_property_map<Point>::type>;
    m.input.clear();
    for (const glm::dvec2& q : points)
        m.input.emplace_back(q.x, q.y);
    CGAL::spatial_sort(m.order.begin(), m.order.end(), SortTraits(CGAL::make_property_map(m.input)),
                       CGAL::Hilbert_sort_middle_policy());
    m.handles.assign(points.size(), Cdt::Vertex_handle());
    Cdt::Face_handle hint;
    for (std::size_t i : m.order) {
        Cdt::Vertex_handle v = m.cdt.insert(m.input[i], hint);
        if (v->info().index == kNone) {
            v->info().index = static_cast<std::uint32_t>(i);
            m.handles[i] = v;
        }
        hint = v->face();
    }
    std::size_t merged = 0;
    for (const auto& h : m.handles)
        if (h == Cdt::Vertex_handle()) ++merged;
    if (merged) {
        result.ok = false;
        for (std::size_t i = 0; i < points.size() && !result.hasProblemPoint; ++i)
            if (m.handles[i] == Cdt::Vertex_handle()) {
                result.hasProblemPoint = true;
                result.problemPoint = points[i];
            }
        result.problem =
            std::to_string(merged) + " cut point(s) coincide with another in the cut plane";
        return;
    }

    for (const glm::uvec2& s : segments) {
        if (s.x >= points.size() || s.y >= points.size() || s.x == s.y) continue;
        m.cdt.insert_constraint(m.handles[s.x], m.handles[s.y]);
    }
    if (m.cdt.number_of_vertices() != points.size()) {
        result.ok = false;
        result.problem = "cut loops cross each other (is the input self-intersecting?)";
        for (auto v = m.cdt.finite_vertices_begin(); v != m.cdt.finite_vertices_end(); ++v)
            if (v->info().index == kNone) {
                result.hasProblemPoint = true;
                result.problemPoint = {CGAL::to_double(v->point().x()),
                                       CGAL::to_double(v->point().y())};
                break;
            }
        return;
    }

    // Nesting levels, as in CGAL's polygon-with-holes example: level 0 outside every loop, +1
    // per segment crossed; each connected set of faces at an odd level is a region.
    for (auto f = m.cdt.all_faces_begin(); f != m.cdt.all_faces_end(); ++f)
        f->info() = FaceInfo{};
    m.border.clear();
    std::uint32_t regionCount = 0;
    m.flood(m.cdt.infinite_face(), 0, kNone);
    while (!m.border.empty()) {
        Cdt::Edge e = m.border.back();
        m.border.pop_back();
        FaceHandle n = e.first->neighbor(e.second);
        if (n->info().nestingLevel != -1) continue;
        const int level = e.first->info().nestingLevel + 1;
        m.flood(n, level, level % 2 == 1 ? regionCount++ : kNone);
    }
    m.next.assign(points.size(), kNone);
    bool simple = true;
    for (const glm::uvec2& sg : segments) {
        if (sg.x >= points.size() || sg.y >= points.size() || sg.x == sg.y) continue;
        simple &= m.next[sg.x] == kNone;
        m.next[sg.x] = sg.y;
    }
    // The cap faces, with their constrained sides; with `check`, false as soon as a side is
    // not a segment running counter-clockwise around the face (the cap on its left).
    auto emit = [&](bool (*isCap)(const FaceInfo&), bool check) {
        for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) {
            if (!isCap(f->info())) continue;
            const std::uint32_t c[3] = {f->vertex(0)->info().index, f->vertex(1)->info().index,
                                        f->vertex(2)->info().index};
            result.triangles.emplace_back(c[0], c[1], c[2]);
            result.triangleRegion.push_back(f->info().region);
            std::uint8_t sides = 0;
            // CGAL numbers an edge by the vertex opposite it: side k (corner k to k+1) is edge
            // k+2.
            for (int k = 0; k < 3; ++k)
                if (f->is_constrained((k + 2) % 3)) {
                    sides |= std::uint8_t(1u << k);
                    const std::uint32_t a = c[k], b = c[(k + 1) % 3];
                    if (check && (m.next[a] != b || m.next[b] == a)) return false;
                }
            result.constrainedSides.push_back(sides);
        }
        return true;
    };
    auto oddLevel = +[](const FaceInfo& i) { return i.nestingLevel % 2 == 1; };
    // The usual cut: every odd face has its loops running counter-clockwise around it and the
    // even ones clockwise, so winding numbers are the levels' parity (0 and 1) and both rules
    // give these faces.
    if (simple && emit(oddLevel, true)) {
        result.regionCount = regionCount;
        result.maxWinding = result.triangles.empty() ? 0 : 1;
        return;
    }
    result.triangles.clear();
    result.triangleRegion.clear();
    result.constrainedSides.clear();

    // Winding numbers (a face on a segment's left winds one more than the face on its right).
    // Loops where every point has one outgoing segment step by a lookup of the point's
    // successor; otherwise each segment's flow is put on the faces of its edge.
    auto segmentEdge = [&](const glm::uvec2& sg, FaceHandle& left, FaceHandle& right) {
        FaceHandle f;
        int i = 0;
        if (sg.x >= points.size() || sg.y >= points.size() || sg.x == sg.y ||
            !m.cdt.is_edge(m.handles[sg.x], m.handles[sg.y], f, i))
            return -1;
        const bool isLeft = f->vertex(Cdt::ccw(i)) == m.handles[sg.x];
        left = isLeft ? f : f->neighbor(i);
        right = isLeft ? f->neighbor(i) : f;
        return isLeft ? i : m.cdt.mirror_index(f, i);
    };
    if (!simple)
        for (const glm::uvec2& sg : segments) {
            FaceHandle left, right;
            const int i = segmentEdge(sg, left, right);
            if (i < 0) continue;
            left->info().flow[i] = static_cast<std::int8_t>(left->info().flow[i] + 1);
            const int j = m.cdt.mirror_index(left, i);
            right->info().flow[j] = static_cast<std::int8_t>(right->info().flow[j] - 1);
        }
    if (!m.windings(simple)) {
        result.ok = false;
        result.problem = "the cut loops do not run as closed loops of one direction (is the input "
                         "inconsistently oriented or self-intersecting?)";
        return;
    }
    for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) {
        result.minWinding = std::min(result.minWinding, f->info().winding);
        result.maxWinding = std::max(result.maxWinding, f->info().winding);
    }
    if (result.minWinding < 0 || result.maxWinding > 1)
        for (std::size_t k = 0; k < segments.size(); ++k) {
            FaceHandle left, right;
            if (segmentEdge(segments[k], left, right) >= 0)
                result.segmentWinding[k] = left->info().winding;
        }

    bool (*isCap)(const FaceInfo&) =
        rule == FillRule::EvenOdd ? oddLevel : +[](const FaceInfo& i) { return i.winding != 0; };
    for (auto f = m.cdt.all_faces_begin(); f != m.cdt.all_faces_end(); ++f)
        f->info().region = kNone;
    result.regionCount = m.regions(isCap);
    emit(isCap, false);
}

} // namespace kage::cutting
