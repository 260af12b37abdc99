// The cap CDT. One of the two translation units that include CGAL (the other is ReferenceClip.cpp).

#include "runtime/cutting/CapTriangulator.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <limits>
#include <utility>

namespace kage::cutting {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct VertexInfo {
    std::uint32_t index = kNone; // kNone: a point CGAL made where two segments cross
};

struct FaceInfo {
    int nestingLevel = -1;
    std::uint32_t region = kNone;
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
};

CapTriangulator::CapTriangulator() : m_impl(std::make_unique<Impl>()) {}
CapTriangulator::~CapTriangulator() = default;
CapTriangulator::CapTriangulator(CapTriangulator&&) noexcept = default;
CapTriangulator& CapTriangulator::operator=(CapTriangulator&&) noexcept = default;

void CapTriangulator::triangulate(std::span<const glm::dvec2> points,
                                  std::span<const glm::uvec2> segments, Result& result) {
    result.triangles.clear();
    result.triangleRegion.clear();
    result.constrainedSides.clear();
    result.regionCount = 0;
    result.ok = true;
    result.problem.clear();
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
        return;
    }

    // Nesting levels, as in CGAL's polygon-with-holes example: level 0 outside every loop, +1
    // per segment crossed. Odd levels are inside the solid.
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
        int level = e.first->info().nestingLevel + 1;
        m.flood(n, level, (level % 2 == 1) ? regionCount++ : kNone);
    }
    result.regionCount = regionCount;

    for (auto f = m.cdt.finite_faces_begin(); f != m.cdt.finite_faces_end(); ++f) {
        if (f->info().nestingLevel % 2 != 1) continue;
        result.triangles.emplace_back(f->vertex(0)->info().index, f->vertex(1)->info().index,
                                      f->vertex(2)->info().index);
        result.triangleRegion.push_back(f->info().region);
        std::uint8_t sides = 0;
        // CGAL numbers an edge by the vertex opposite it: side k (corner k to k+1) is edge k+2.
        for (int k = 0; k < 3; ++k)
            if (f->is_constrained((k + 2) % 3)) sides |= std::uint8_t(1u << k);
        result.constrainedSides.push_back(sides);
    }
}

} // namespace kage::cutting
