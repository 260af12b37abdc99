// CGAL's clip as the reference for tests and benchmarks. One of the two translation units that
// include CGAL (the other is CapTriangulator.cpp).

#include "runtime/cutting/ReferenceClip.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <vector>

namespace kage::cutting::reference {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

double volumeOf(const SurfaceMesh& m) {
    double sum = 0;
    for (auto f : m.faces()) {
        std::vector<Kernel::Point_3> p;
        for (auto v : m.vertices_around_face(m.halfedge(f)))
            p.push_back(m.point(v));
        for (std::size_t i = 1; i + 1 < p.size(); ++i) {
            const auto& a = p[0];
            const auto& b = p[i];
            const auto& c = p[i + 1];
            sum += a.x() * (b.y() * c.z() - b.z() * c.y()) -
                   a.y() * (b.x() * c.z() - b.z() * c.x()) +
                   a.z() * (b.x() * c.y() - b.y() * c.x());
        }
    }
    return sum / 6.0;
}

Kernel::Plane_3 toPlane(const CutPlane& plane, bool keepAbove) {
    // CGAL's clip keeps the negative side (opposite the normal): flip to keep the side above.
    glm::dvec3 n = keepAbove ? -plane.normal : plane.normal;
    return Kernel::Plane_3(n.x, n.y, n.z, -glm::dot(n, plane.point));
}

} // namespace

struct ReferenceClipper::Impl {
    SurfaceMesh mesh;
    double inputVolume = 0;
    bool valid = true;
};

ReferenceClipper::ReferenceClipper(const geometry::Mesh& mesh) : m_impl(std::make_unique<Impl>()) {
    const geometry::Topology& topology = mesh.topology();
    std::vector<SurfaceMesh::Vertex_index> vertices(topology.pointCount());
    for (std::size_t p = 0; p < topology.pointCount(); ++p) {
        const glm::vec3& q = topology.pointPosition(static_cast<std::uint32_t>(p));
        vertices[p] = m_impl->mesh.add_vertex(Kernel::Point_3(q.x, q.y, q.z));
    }
    for (std::size_t t = 0; t < topology.triangleCount(); ++t) {
        glm::uvec3 f = topology.trianglePoints(t);
        if (f.x == f.y || f.y == f.z || f.z == f.x) continue;
        if (m_impl->mesh.add_face(vertices[f.x], vertices[f.y], vertices[f.z]) ==
            SurfaceMesh::null_face())
            m_impl->valid = false;
    }
    m_impl->inputVolume = volumeOf(m_impl->mesh);
}

ReferenceClipper::~ReferenceClipper() = default;

bool ReferenceClipper::valid() const {
    return m_impl->valid;
}

ClipCounts ReferenceClipper::pieceCounts(const CutPlane& plane) const {
    ClipCounts counts;
    if (!m_impl->valid) {
        counts.ok = false;
        counts.problem = "the mesh is not a manifold CGAL can load";
        return counts;
    }
    const double minVolume = 1e-13 * std::abs(m_impl->inputVolume);
    for (bool above : {true, false}) {
        SurfaceMesh copy = m_impl->mesh;
        try {
            if (!PMP::clip(copy, toPlane(plane, above), CGAL::parameters::clip_volume(true))) {
                counts.ok = false;
                counts.problem = "CGAL clip failed";
                return counts;
            }
        } catch (const std::exception& e) {
            counts.ok = false;
            counts.problem = std::string("CGAL clip threw: ") + e.what();
            return counts;
        }
        std::vector<SurfaceMesh> components;
        PMP::split_connected_components(copy, components);
        std::size_t pieces = 0;
        double volume = 0;
        for (const SurfaceMesh& c : components) {
            double v = volumeOf(c);
            volume += v;
            if (v > minVolume) ++pieces; // a shell of negative volume is a cavity inside another
        }
        (above ? counts.above : counts.below) = pieces;
        (above ? counts.aboveVolume : counts.belowVolume) = volume;
    }
    return counts;
}

double ReferenceClipper::timedClipBothSides(const CutPlane& plane) const {
    SurfaceMesh above = m_impl->mesh, below = m_impl->mesh;
    auto start = std::chrono::steady_clock::now();
    PMP::clip(above, toPlane(plane, true), CGAL::parameters::clip_volume(true));
    PMP::clip(below, toPlane(plane, false), CGAL::parameters::clip_volume(true));
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

ClipCounts cgalClipPieceCounts(const geometry::Mesh& mesh, const CutPlane& plane) {
    return ReferenceClipper(mesh).pieceCounts(plane);
}

} // namespace kage::cutting::reference
