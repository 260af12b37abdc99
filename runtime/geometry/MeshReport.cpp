#include "runtime/geometry/MeshReport.h"

#include "runtime/core/Text.h"
#include "runtime/geometry/Primitives.h"

namespace kage::geometry {

namespace {

std::string number(double v) {
    return core::formatNumber(v);
}
std::string vec(const glm::vec3& v) {
    return "[" + core::formatFloat(v.x) + "," + core::formatFloat(v.y) + "," +
           core::formatFloat(v.z) + "]";
}
std::string vecText(const glm::vec3& v) {
    return core::formatFloat(v.x) + " " + core::formatFloat(v.y) + " " + core::formatFloat(v.z);
}
const char* yes(bool b) {
    return b ? "yes" : "no";
}
const char* jsonBool(bool b) {
    return b ? "true" : "false";
}

} // namespace

MeshReport reportMesh(const Mesh& mesh) {
    MeshReport r;
    const Topology& t = mesh.topology();
    r.triangles = mesh.triangleCount();
    r.vertices = mesh.vertexCount();
    r.points = t.pointCount();
    r.edges = t.edgeCount();
    for (const Submesh& s : mesh.submeshes)
        r.submeshes.push_back({s.name, s.material, 0});
    for (std::uint32_t s : mesh.triangleSubmesh)
        if (s < r.submeshes.size()) r.submeshes[s].triangles++;
    r.bounds = computeBounds(mesh);
    r.sphere = computeBoundingSphere(mesh);
    r.closed = t.isClosed();
    r.manifold = t.isManifold();
    r.consistentlyOriented = t.isConsistentlyOriented();
    r.boundaryEdges = t.boundaryEdges().size();
    r.boundaryLoops = t.boundaryLoopCount();
    r.nonManifoldEdges = t.nonManifoldEdges().size();
    r.nonManifoldPoints = t.nonManifoldPoints().size();
    r.degenerateTriangles = t.degenerateTriangles().size();
    r.components = t.componentCount();
    r.eulerCharacteristic = t.eulerCharacteristic();
    r.surfaceArea = surfaceArea(mesh);
    if (r.closed) r.volume = signedVolume(mesh);
    r.hasNormals = !mesh.normals.empty();
    r.hasUvs = !mesh.uv0.empty();
    r.hasTangents = !mesh.tangents.empty();
    r.hasColors = !mesh.colors.empty();
    r.hasSkin = !mesh.skinJoints.empty();
    auto edgeAt = [&](std::uint32_t e) {
        return MeshReport::EdgeLocation{t.pointPosition(t.edge(e).a), t.pointPosition(t.edge(e).b)};
    };
    for (std::size_t i = 0; i < t.boundaryEdges().size() && i < MeshReport::kMaxLocations; ++i)
        r.boundaryEdgeLocations.push_back(edgeAt(t.boundaryEdges()[i]));
    for (std::size_t i = 0; i < t.nonManifoldEdges().size() && i < MeshReport::kMaxLocations; ++i)
        r.nonManifoldEdgeLocations.push_back(edgeAt(t.nonManifoldEdges()[i]));
    for (std::size_t i = 0; i < t.nonManifoldPoints().size() && i < MeshReport::kMaxLocations; ++i)
        r.nonManifoldPointLocations.push_back(t.pointPosition(t.nonManifoldPoints()[i]));
    return r;
}

std::string MeshReport::toText() const {
    std::string s;
    s += "triangles: " + std::to_string(triangles) + "\n";
    s += "vertices: " + std::to_string(vertices) + " (" + std::to_string(points) + " positions)\n";
    s += "submeshes: " + std::to_string(submeshes.size()) + "\n";
    for (const SubmeshInfo& m : submeshes)
        s += "  " + (m.name.empty() ? std::string("(unnamed)") : m.name) + "  material " +
             (m.material.empty() ? std::string("(default)") : m.material) + "  " +
             std::to_string(m.triangles) + " triangles\n";
    if (bounds.empty()) {
        s += "bounds: empty\n";
    } else {
        s += "bounds: min " + vecText(bounds.min) + "  max " + vecText(bounds.max) + "  size " +
             vecText(bounds.size()) + "\n";
        s += "bounding sphere: centre " + vecText(sphere.center) + "  radius " +
             core::formatFloat(sphere.radius) + "\n";
    }
    s += std::string("closed: ") + yes(closed) + "\n";
    s += std::string("manifold: ") + yes(manifold) + "\n";
    s += std::string("consistently oriented: ") + yes(consistentlyOriented) + "\n";
    s += "boundary edges: " + std::to_string(boundaryEdges) + " (" + std::to_string(boundaryLoops) +
         " loops)\n";
    s += "non-manifold edges: " + std::to_string(nonManifoldEdges) + "\n";
    s += "non-manifold vertices: " + std::to_string(nonManifoldPoints) + "\n";
    if (degenerateTriangles)
        s += "degenerate triangles: " + std::to_string(degenerateTriangles) + "\n";
    s += "components: " + std::to_string(components) + "\n";
    s += "surface area: " + number(surfaceArea) + "\n";
    s += "volume: " + (volume ? number(*volume) : std::string("n/a (not closed)")) + "\n";
    for (const EdgeLocation& e : nonManifoldEdgeLocations)
        s += "  non-manifold edge " + vecText(e.a) + " - " + vecText(e.b) + "\n";
    for (const glm::vec3& p : nonManifoldPointLocations)
        s += "  non-manifold vertex " + vecText(p) + "\n";
    for (const EdgeLocation& e : boundaryEdgeLocations)
        s += "  boundary edge " + vecText(e.a) + " - " + vecText(e.b) + "\n";
    return s;
}

std::string MeshReport::toJson(const std::string& file) const {
    std::string s = "{";
    if (!file.empty()) s += "\"file\":" + core::jsonQuote(file) + ",";
    s += "\"triangles\":" + std::to_string(triangles);
    s += ",\"vertices\":" + std::to_string(vertices);
    s += ",\"positions\":" + std::to_string(points);
    s += ",\"edges\":" + std::to_string(edges);
    s += ",\"submeshCount\":" + std::to_string(submeshes.size());
    s += ",\"submeshes\":[";
    for (std::size_t i = 0; i < submeshes.size(); ++i) {
        if (i) s += ",";
        s += "{\"name\":" + core::jsonQuote(submeshes[i].name) +
             ",\"material\":" + core::jsonQuote(submeshes[i].material) +
             ",\"triangles\":" + std::to_string(submeshes[i].triangles) + "}";
    }
    s += "]";
    if (bounds.empty()) {
        s += ",\"bounds\":null,\"boundingSphere\":null";
    } else {
        s += ",\"bounds\":{\"min\":" + vec(bounds.min) + ",\"max\":" + vec(bounds.max) +
             ",\"size\":" + vec(bounds.size()) + "}";
        s += ",\"boundingSphere\":{\"center\":" + vec(sphere.center) +
             ",\"radius\":" + core::formatFloat(sphere.radius) + "}";
    }
    s += std::string(",\"closed\":") + jsonBool(closed);
    s += std::string(",\"manifold\":") + jsonBool(manifold);
    s += std::string(",\"consistentlyOriented\":") + jsonBool(consistentlyOriented);
    s += ",\"boundaryEdges\":" + std::to_string(boundaryEdges);
    s += ",\"boundaryLoops\":" + std::to_string(boundaryLoops);
    s += ",\"nonManifoldEdges\":" + std::to_string(nonManifoldEdges);
    s += ",\"nonManifoldVertices\":" + std::to_string(nonManifoldPoints);
    s += ",\"degenerateTriangles\":" + std::to_string(degenerateTriangles);
    s += ",\"components\":" + std::to_string(components);
    s += ",\"eulerCharacteristic\":" + std::to_string(eulerCharacteristic);
    s += ",\"surfaceArea\":" + number(surfaceArea);
    s += ",\"volume\":" + (volume ? number(*volume) : std::string("null"));
    s += ",\"attributes\":{\"normals\":" + std::string(jsonBool(hasNormals)) +
         ",\"uvs\":" + jsonBool(hasUvs) + ",\"tangents\":" + jsonBool(hasTangents) +
         ",\"colors\":" + jsonBool(hasColors) + ",\"skin\":" + jsonBool(hasSkin) + "}";
    auto edges = [&](const std::vector<EdgeLocation>& list) {
        std::string out = "[";
        for (std::size_t i = 0; i < list.size(); ++i)
            out += (i ? "," : "") + std::string("[") + vec(list[i].a) + "," + vec(list[i].b) + "]";
        return out + "]";
    };
    s += ",\"locations\":{\"boundaryEdges\":" + edges(boundaryEdgeLocations) +
         ",\"nonManifoldEdges\":" + edges(nonManifoldEdgeLocations) + ",\"nonManifoldVertices\":[";
    for (std::size_t i = 0; i < nonManifoldPointLocations.size(); ++i)
        s += (i ? "," : "") + vec(nonManifoldPointLocations[i]);
    s += "]}}";
    return s;
}

} // namespace kage::geometry
