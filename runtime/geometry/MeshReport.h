#pragma once

#include "runtime/geometry/Bounds.h"
#include "runtime/geometry/Mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace kage::geometry {

/**
 * What a level designer checks before placing an asset (`kage mesh`, the studio's asset
 * inspector): counts, bounds, and the topology verdicts with where the problems are.
 */
struct MeshReport {
    struct SubmeshInfo {
        std::string name, material;
        std::size_t triangles = 0;
    };
    struct EdgeLocation {
        glm::vec3 a{0.0f}, b{0.0f};
    };

    std::size_t triangles = 0, vertices = 0, points = 0, edges = 0;
    std::vector<SubmeshInfo> submeshes;
    Aabb bounds;
    BoundingSphere sphere;
    bool closed = false, manifold = false, consistentlyOriented = false;
    std::size_t boundaryEdges = 0, boundaryLoops = 0, nonManifoldEdges = 0, nonManifoldPoints = 0;
    std::size_t degenerateTriangles = 0, components = 0;
    long long eulerCharacteristic = 0;
    double surfaceArea = 0.0;
    std::optional<double> volume; // closed meshes only
    bool hasNormals = false, hasUvs = false, hasTangents = false, hasColors = false,
         hasSkin = false;
    /** The first few problem places (at most kMaxLocations of each kind). */
    std::vector<EdgeLocation> boundaryEdgeLocations, nonManifoldEdgeLocations;
    std::vector<glm::vec3> nonManifoldPointLocations;

    static constexpr std::size_t kMaxLocations = 16;

    /** Lines for a terminal: "triangles: 12", "closed: yes", ... */
    std::string toText() const;
    /** One JSON object (`file` added when given). */
    std::string toJson(const std::string& file = {}) const;
};

MeshReport reportMesh(const Mesh& mesh);

} // namespace kage::geometry
