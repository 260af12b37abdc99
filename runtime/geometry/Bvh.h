#pragma once

#include "runtime/geometry/Bounds.h"
#include "runtime/geometry/Mesh.h"

#include <limits>
#include <optional>
#include <vector>

namespace kage::geometry {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // need not be unit length; t is in its units
    float tMin = 0.0f;
    float tMax = std::numeric_limits<float>::infinity();
};

struct RayHit {
    std::uint32_t triangle = 0; // index into the mesh's triangles
    float t = 0.0f;
    glm::vec2 barycentric{0.0f}; // weights of corners 1 and 2; corner 0 has 1 - u - v
};

/** Points x with dot(normal, x) == offset. Positive side: dot(normal, x) > offset. */
struct Plane {
    glm::vec3 normal{0.0f, 1.0f, 0.0f};
    float offset = 0.0f;

    static Plane through(const glm::vec3& point, const glm::vec3& normal) {
        return {normal, glm::dot(normal, point)};
    }
    float signedDistance(const glm::vec3& p) const { return glm::dot(normal, p) - offset; }
};

struct ClosestPoint {
    std::uint32_t triangle = 0;
    glm::vec3 point{0.0f};
    float distance = std::numeric_limits<float>::infinity();
};

/**
 * Bounding volume hierarchy over a mesh's triangles (binned SAH build, 4 triangles a leaf).
 * It copies the triangle corners it needs, so it stays valid when the mesh changes or dies;
 * rebuild it after edits. Triangles with out-of-range indices are left out.
 *
 * Queries: closest ray hit (both faces count; equal t resolves to the lower triangle index, so
 * results equal a brute-force loop), any-hit occlusion, triangles touching or crossing a plane
 * (what a cut has to split), triangles whose boxes overlap a box, and the closest surface point.
 *
 * \code
 * Bvh bvh = Bvh::build(mesh);
 * if (auto hit = bvh.raycast({eye, forward})) damage(hit->triangle);
 * std::vector<std::uint32_t> split = bvh.trianglesOnPlane(Plane::through(p, n));
 * \endcode
 */
class Bvh {
public:
    struct Node {
        Aabb bounds;
        std::uint32_t first =
            0; // leaf: first entry in the triangle order; inner: index of the left child
        std::uint32_t count =
            0; // leaf: triangle count; 0 for an inner node (right child = left + 1)
    };

    static Bvh build(const Mesh& mesh);

    std::optional<RayHit> raycast(const Ray& ray) const;
    bool occluded(const Ray& ray) const;
    /** Triangles with corners on both sides of the plane or touching it, ascending. */
    std::vector<std::uint32_t> trianglesOnPlane(const Plane& plane) const;
    /** Triangles whose bounding box overlaps `box`, ascending. */
    std::vector<std::uint32_t> trianglesInBox(const Aabb& box) const;
    /** Closest point on the surface within maxDistance (distance is infinite when none). */
    ClosestPoint closestPoint(const glm::vec3& p,
                              float maxDistance = std::numeric_limits<float>::infinity()) const;

    Aabb bounds() const { return m_nodes.empty() ? Aabb{} : m_nodes[0].bounds; }
    std::size_t triangleCount() const { return m_order.size(); }
    const std::vector<Node>& nodes() const { return m_nodes; }

    /** Möller-Trumbore against one triangle, the test the BVH uses (for brute-force checks). */
    static std::optional<RayHit> intersect(const Ray& ray, const glm::vec3& a, const glm::vec3& b,
                                           const glm::vec3& c);

private:
    std::vector<Node> m_nodes;
    std::vector<std::uint32_t> m_order; // triangle ids in leaf order
    std::vector<glm::vec3> m_corners;   // 3 per entry of m_order
};

} // namespace kage::geometry
