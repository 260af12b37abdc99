#include "runtime/geometry/internal/ModelChecks.h"

#include "runtime/core/Text.h"

#include <cmath>

namespace kage::geometry {

namespace {

/** One drawn copy of a mesh in flatten(): which mesh, and the node that places it (-1: none). */
struct Instance {
    int mesh = -1;
    int node = -1;
};

/** The copies flatten() appends, in its order. */
std::vector<Instance> instancesOf(const ImportedModel& model) {
    std::vector<Instance> instances;
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        int mesh = model.nodes[n].mesh;
        if (mesh >= 0 && mesh < static_cast<int>(model.meshes.size()))
            instances.push_back({mesh, static_cast<int>(n)});
    }
    if (instances.empty())
        for (std::size_t m = 0; m < model.meshes.size(); ++m)
            instances.push_back({static_cast<int>(m), -1});
    return instances;
}

/** Index of the first vector with a component that is not finite, or values.size(). */
template <class Vector> std::size_t firstNotFinite(const std::vector<Vector>& values) {
    for (std::size_t i = 0; i < values.size(); ++i)
        for (int c = 0; c < Vector::length(); ++c)
            if (!std::isfinite(values[i][c])) return i;
    return values.size();
}

template <class Vector> bool allFinite(const std::vector<Vector>& values) {
    return firstNotFinite(values) == values.size();
}

std::string meshName(const ImportedModel& model, std::size_t m) {
    // glTF names its meshes by index in the file; the other formats have one mesh.
    if (!model.nodes.empty() || model.meshes.size() > 1) return "meshes[" + std::to_string(m) + "]";
    return "the mesh";
}

} // namespace

std::pair<core::SourceLocation, std::string>
ImportedModel::placeOf(const FaceOrigin& origin) const {
    if (origin.mesh >= 0)
        return {{file},
                "meshes[" + std::to_string(origin.mesh) + "].primitives[" +
                    std::to_string(origin.face) + "]: "};
    if (origin.line > 0) return {{file, origin.line, origin.column}, ""};
    if (origin.face >= 0) return {{file}, "face " + std::to_string(origin.face) + ": "};
    return {{file}, ""};
}

std::pair<core::SourceLocation, std::string> ImportedModel::placeOfTriangle(std::size_t t) const {
    for (const Instance& instance : instancesOf(*this)) {
        std::size_t count = meshes[std::size_t(instance.mesh)].triangleCount();
        if (t >= count) {
            t -= count;
            continue;
        }
        const std::size_t m = std::size_t(instance.mesh);
        if (m < triangleOrigins.size() && t < triangleOrigins[m].size())
            return placeOf(triangleOrigins[m][t]);
        return {{file}, "mesh " + std::to_string(m) + ", triangle " + std::to_string(t) + ": "};
    }
    return {{file}, ""};
}

bool reportNonManifoldEdge(const ImportedModel& model, const Mesh& flat,
                           core::Diagnostics& diagnostics, bool asError) {
    const Topology& topology = flat.topology();
    const std::vector<std::uint32_t>& edges = topology.nonManifoldEdges();
    if (edges.empty()) return false;
    std::uint32_t firstEdge = edges.front(), firstTriangle = ~0u;
    for (std::uint32_t e : edges)
        for (std::uint32_t t : topology.edgeTriangles(e))
            if (t < firstTriangle) firstTriangle = t, firstEdge = e;
    auto point = [&](std::uint32_t p) {
        const glm::vec3& q = topology.pointPosition(p);
        return core::formatFloat(q.x) + " " + core::formatFloat(q.y) + " " + core::formatFloat(q.z);
    };
    const Topology::Edge& edge = topology.edge(firstEdge);
    auto [where, prefix] = model.placeOfTriangle(firstTriangle);
    std::string message =
        prefix + "this face is on a non-manifold edge (" + point(edge.a) + ") - (" + point(edge.b) +
        ") that " + std::to_string(topology.edgeTriangles(firstEdge).size()) +
        " triangles share; " + std::to_string(edges.size()) + " non-manifold edge(s) in all";
    if (asError)
        diagnostics.error(where, message);
    else
        diagnostics.warning(where, message);
    return true;
}

namespace detail {

bool checkModel(const ImportedModel& model, core::Diagnostics& diagnostics) {
    const std::string& file = model.file;
    std::size_t triangles = 0;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const Mesh& mesh = model.meshes[m];
        triangles += mesh.triangleCount();
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            const glm::vec3& p = mesh.positions[v];
            if (!(std::abs(p.x) <= 1e18f && std::abs(p.y) <= 1e18f && std::abs(p.z) <= 1e18f)) {
                diagnostics.error({file}, meshName(model, m) + ": vertex " + std::to_string(v) +
                                              " has a position that is not a finite number "
                                              "below 1e18");
                return false;
            }
        }
        auto attribute = [&](const auto& values, const char* what) {
            std::size_t v = firstNotFinite(values);
            if (v == values.size()) return true;
            diagnostics.error({file}, meshName(model, m) + ": vertex " + std::to_string(v) +
                                          " has a " + what + " that is not a finite number");
            return false;
        };
        if (!attribute(mesh.normals, "normal") || !attribute(mesh.tangents, "tangent") ||
            !attribute(mesh.uv0, "texture coordinate") ||
            !attribute(mesh.uv1, "second texture coordinate") ||
            !attribute(mesh.colors, "colour") || !attribute(mesh.skinWeights, "skin weight"))
            return false;
    }
    for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        const ImportedNode& node = model.nodes[n];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!(std::abs(node.world[c][r]) <= 1e9f)) {
                    diagnostics.error({file}, "nodes[" + std::to_string(n) + "] (`" + node.name +
                                                  "`): its transform is not finite or over 1e9");
                    return false;
                }
    }
    if (triangles == 0) {
        auto [where, prefix] = model.placeOf(model.noTrianglesAt);
        if (where.line == 0 && prefix.empty() && model.nodes.empty() &&
            model.noTrianglesAt.mesh < 0 && model.meshes.size() == 1)
            where = {file, 1, 1}; // a text file with no face at all: say so at its start
        diagnostics.error(where, prefix + "the file has no triangles (nothing to draw, cut or "
                                          "collide with)");
        return false;
    }
    return true;
}

bool checkFlattened(const ImportedModel& model, const Mesh& flat, core::Diagnostics& diagnostics) {
    if (flat.triangleCount() == 0) {
        auto [where, prefix] = model.placeOf(model.noTrianglesAt);
        diagnostics.error(where, prefix + "no node draws a mesh with triangles");
        return false;
    }
    if (allFinite(flat.positions) && allFinite(flat.normals) && allFinite(flat.tangents))
        return true;
    // Name the node whose transform made it: walk the copies in flatten()'s order.
    std::size_t bad = 0;
    for (std::size_t v = 0; v < flat.positions.size(); ++v) {
        bool ok = std::isfinite(flat.positions[v].x) && std::isfinite(flat.positions[v].y) &&
                  std::isfinite(flat.positions[v].z);
        if (v < flat.normals.size())
            ok = ok && std::isfinite(flat.normals[v].x) && std::isfinite(flat.normals[v].y) &&
                 std::isfinite(flat.normals[v].z);
        if (v < flat.tangents.size())
            ok = ok && std::isfinite(flat.tangents[v].x) && std::isfinite(flat.tangents[v].y) &&
                 std::isfinite(flat.tangents[v].z);
        if (!ok) {
            bad = v;
            break;
        }
    }
    std::string node;
    for (const Instance& instance : instancesOf(model)) {
        std::size_t count = model.meshes[std::size_t(instance.mesh)].vertexCount();
        if (bad >= count) {
            bad -= count;
            continue;
        }
        if (instance.node >= 0)
            node = "nodes[" + std::to_string(instance.node) + "] (`" +
                   model.nodes[std::size_t(instance.node)].name + "`): ";
        break;
    }
    diagnostics.error({model.file}, node + "a vertex is not finite once the node transforms are "
                                           "applied (a scale of 0 or an overflow)");
    return false;
}

} // namespace detail

} // namespace kage::geometry
