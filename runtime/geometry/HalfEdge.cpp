#include "runtime/geometry/HalfEdge.h"

#include "runtime/geometry/internal/OpenMeshAdapter.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace kage::geometry {

HalfEdgeMesh::Impl::Impl() {
    mesh.add_property(cornerVertex, "kage:cornerVertex");
    mesh.add_property(faceSubmesh, "kage:faceSubmesh");
    mesh.add_property(faceOrigin, "kage:faceOrigin");
}

HalfEdgeMesh::HalfEdgeMesh() : m_impl(std::make_unique<Impl>()) {}
HalfEdgeMesh::~HalfEdgeMesh() = default;
HalfEdgeMesh::HalfEdgeMesh(HalfEdgeMesh&&) noexcept = default;
HalfEdgeMesh& HalfEdgeMesh::operator=(HalfEdgeMesh&&) noexcept = default;

std::size_t HalfEdgeMesh::vertexCount() const {
    return m_impl->mesh.n_vertices();
}
std::size_t HalfEdgeMesh::faceCount() const {
    return m_impl->mesh.n_faces();
}
std::size_t HalfEdgeMesh::edgeCount() const {
    return m_impl->mesh.n_edges();
}
std::size_t HalfEdgeMesh::separatedFaceCount() const {
    return m_impl->separatedFaces;
}
std::size_t HalfEdgeMesh::boundaryEdgeCount() const {
    std::size_t n = 0;
    for (auto e : m_impl->mesh.edges())
        if (m_impl->mesh.is_boundary(e)) ++n;
    return n;
}

HalfEdgeMesh toHalfEdge(const Mesh& mesh) {
    HalfEdgeMesh result;
    HalfEdgeMesh::Impl& he = result.impl();
    OMesh& om = he.mesh;
    const Topology& topology = mesh.topology();
    const std::size_t vertexCount = mesh.vertexCount();

    he.attributes = mesh;
    he.attributes.indices.clear();
    he.attributes.triangleSubmesh.clear();

    om.reserve(topology.pointCount(), topology.edgeCount(), mesh.triangleCount());
    std::vector<OMesh::VertexHandle> pointVertex(topology.pointCount());
    for (std::uint32_t p = 0; p < topology.pointCount(); ++p) {
        const glm::vec3& q = topology.pointPosition(p);
        pointVertex[p] = om.add_vertex(OMesh::Point(q.x, q.y, q.z));
    }
    const std::vector<std::uint32_t>& degenerate = topology.degenerateTriangles();
    std::size_t nextDegenerate = 0;
    for (std::uint32_t t = 0; t < mesh.triangleCount(); ++t) {
        std::uint32_t submesh = t < mesh.triangleSubmesh.size() ? mesh.triangleSubmesh[t] : 0;
        const std::uint32_t* corners = &mesh.indices[3 * t];
        if (nextDegenerate < degenerate.size() && degenerate[nextDegenerate] == t) {
            ++nextDegenerate;
            // Out-of-range indices cannot be kept at all; a valid Mesh has none.
            if (corners[0] < vertexCount && corners[1] < vertexCount && corners[2] < vertexCount)
                he.degenerate.push_back({t, submesh, {corners[0], corners[1], corners[2]}});
            continue;
        }
        OMesh::VertexHandle v[3];
        for (int k = 0; k < 3; ++k)
            v[k] = pointVertex[topology.pointOfVertex(corners[k])];
        OMesh::FaceHandle f = om.add_face(v[0], v[1], v[2]);
        if (!f.is_valid()) {
            // Non-manifold here: give the face its own copies of the points, as OpenMesh's importer
            // does.
            for (int k = 0; k < 3; ++k)
                v[k] = om.add_vertex(OMesh::Point(om.point(v[k])));
            f = om.add_face(v[0], v[1], v[2]);
            ++he.separatedFaces;
        }
        om.property(he.faceSubmesh, f) = submesh;
        om.property(he.faceOrigin, f) = t;
        for (auto h : om.fh_range(f)) {
            OMesh::VertexHandle to = om.to_vertex_handle(h);
            int k = to == v[0] ? 0 : to == v[1] ? 1 : 2;
            om.property(he.cornerVertex, h) = corners[k];
        }
    }
    return result;
}

Mesh fromHalfEdge(const HalfEdgeMesh& halfEdge) {
    const HalfEdgeMesh::Impl& he = halfEdge.impl();
    const OMesh& om = he.mesh;
    const Mesh& source = he.attributes;

    struct Face {
        std::uint32_t origin, submesh;
        std::uint32_t vertex[3]; // source vertex ids
        glm::vec3 position[3];
    };
    std::vector<Face> faces;
    faces.reserve(om.n_faces() + he.degenerate.size());
    for (auto f : om.faces()) {
        if (om.has_face_status() && om.status(f).deleted()) continue;
        Face face{om.property(he.faceOrigin, f), om.property(he.faceSubmesh, f), {}, {}};
        int k = 0;
        for (auto h : om.fh_range(f)) {
            if (k == 3) break;
            face.vertex[k] = om.property(he.cornerVertex, h);
            const OMesh::Point& p = om.point(om.to_vertex_handle(h));
            face.position[k] = {p[0], p[1], p[2]};
            ++k;
        }
        // add_face makes the face's half-edge the one into its first vertex, so an unchanged face
        // lists its corners in the source order; collapses only ever rotate them.
        faces.push_back(face);
    }
    for (const auto& d : he.degenerate) {
        Face face{d.origin, d.submesh, {d.vertices[0], d.vertices[1], d.vertices[2]}, {}};
        for (int k = 0; k < 3; ++k)
            face.position[k] = source.positions[d.vertices[k]];
        faces.push_back(face);
    }
    std::stable_sort(faces.begin(), faces.end(),
                     [](const Face& a, const Face& b) { return a.origin < b.origin; });

    // Output vertices: one per distinct (source vertex, position), ordered by source vertex so
    // an unchanged mesh comes back in its own order.
    struct Use {
        std::uint32_t vertex;
        glm::vec3 position;
        std::uint32_t order; // first use
    };
    std::vector<Use> uses;
    uses.reserve(faces.size() * 3);
    for (const Face& f : faces)
        for (int k = 0; k < 3; ++k)
            uses.push_back({f.vertex[k], f.position[k], static_cast<std::uint32_t>(uses.size())});
    auto samePlace = [](const glm::vec3& a, const glm::vec3& b) {
        return std::memcmp(&a, &b, sizeof a) == 0 || a == b;
    };
    std::vector<std::uint32_t> order(uses.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (uses[a].vertex != uses[b].vertex) return uses[a].vertex < uses[b].vertex;
        return uses[a].order < uses[b].order;
    });
    std::vector<std::uint32_t> useVertex(uses.size());
    Mesh out;
    out.submeshes = source.submeshes;
    auto copyAttribute = [](const auto& from, auto& to, std::uint32_t v) {
        if (!from.empty()) to.push_back(from[v]);
    };
    for (std::size_t i = 0; i < order.size();) {
        std::size_t groupEnd = i;
        while (groupEnd < order.size() && uses[order[groupEnd]].vertex == uses[order[i]].vertex)
            ++groupEnd;
        // Within one source vertex, each distinct position (a moved copy) is its own vertex.
        std::vector<std::pair<glm::vec3, std::uint32_t>> made;
        for (std::size_t j = i; j < groupEnd; ++j) {
            const Use& u = uses[order[j]];
            std::uint32_t index = 0xffffffffu;
            for (const auto& [position, id] : made)
                if (samePlace(position, u.position)) index = id;
            if (index == 0xffffffffu) {
                index = static_cast<std::uint32_t>(out.positions.size());
                made.push_back({u.position, index});
                out.positions.push_back(u.position);
                copyAttribute(source.normals, out.normals, u.vertex);
                copyAttribute(source.tangents, out.tangents, u.vertex);
                copyAttribute(source.uv0, out.uv0, u.vertex);
                copyAttribute(source.uv1, out.uv1, u.vertex);
                copyAttribute(source.colors, out.colors, u.vertex);
                copyAttribute(source.skinWeights, out.skinWeights, u.vertex);
                copyAttribute(source.skinJoints, out.skinJoints, u.vertex);
            }
            useVertex[order[j]] = index;
        }
        i = groupEnd;
    }
    out.indices.resize(faces.size() * 3);
    out.triangleSubmesh.resize(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f) {
        for (int k = 0; k < 3; ++k)
            out.indices[3 * f + k] = useVertex[3 * f + k];
        out.triangleSubmesh[f] = faces[f].submesh;
    }
    if (out.submeshes.empty() && !faces.empty()) out.submeshes.push_back({});
    return out;
}

} // namespace kage::geometry
