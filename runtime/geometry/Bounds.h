#pragma once

#include "runtime/geometry/Mesh.h"

#include <limits>

namespace kage::geometry {

/** Axis-aligned box. Default-constructed it is empty (min > max) and extends to anything. */
struct Aabb {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void extend(const glm::vec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Aabb& b) {
        min = glm::min(min, b.min);
        max = glm::max(max, b.max);
    }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return empty() ? glm::vec3(0) : max - min; }
    float surfaceArea() const {
        glm::vec3 s = size();
        return 2.0f * (s.x * s.y + s.y * s.z + s.z * s.x);
    }
    bool contains(const glm::vec3& p) const {
        return glm::all(glm::lessThanEqual(min, p)) && glm::all(glm::lessThanEqual(p, max));
    }
    bool overlaps(const Aabb& b) const {
        return glm::all(glm::lessThanEqual(min, b.max)) && glm::all(glm::lessThanEqual(b.min, max));
    }
};

/** A sphere containing every vertex (not the minimal one, but within a few percent of it). */
struct BoundingSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};

/** Box of the vertices that triangles use (unused vertices do not count). */
Aabb computeBounds(const Mesh& mesh);
/** Ritter's sphere refined to enclose every used vertex. */
BoundingSphere computeBoundingSphere(const Mesh& mesh);

} // namespace kage::geometry
