#include "runtime/geometry/Bounds.h"

#include <cmath>

namespace kage::geometry {

namespace {

template <class F> void forEachUsedVertex(const Mesh& mesh, F f) {
    std::vector<char> used(mesh.vertexCount(), 0);
    for (std::uint32_t i : mesh.indices)
        if (i < used.size()) used[i] = 1;
    for (std::size_t v = 0; v < used.size(); ++v)
        if (used[v]) f(mesh.positions[v]);
}

} // namespace

Aabb computeBounds(const Mesh& mesh) {
    Aabb box;
    forEachUsedVertex(mesh, [&](const glm::vec3& p) { box.extend(p); });
    return box;
}

BoundingSphere computeBoundingSphere(const Mesh& mesh) {
    std::vector<glm::vec3> points;
    forEachUsedVertex(mesh, [&](const glm::vec3& p) { points.push_back(p); });
    BoundingSphere s;
    if (points.empty()) return s;
    // Ritter: start from two far-apart points, then grow to take in every point outside.
    auto farthest = [&](const glm::vec3& from) {
        std::size_t best = 0;
        float bestDistance = -1;
        for (std::size_t i = 0; i < points.size(); ++i) {
            float d = glm::dot(points[i] - from, points[i] - from);
            if (d > bestDistance) bestDistance = d, best = i;
        }
        return points[best];
    };
    glm::vec3 a = farthest(points[0]);
    glm::vec3 b = farthest(a);
    glm::dvec3 center = (glm::dvec3(a) + glm::dvec3(b)) * 0.5;
    double radius = glm::length(glm::dvec3(b) - glm::dvec3(a)) * 0.5;
    for (const glm::vec3& p : points) {
        double d = glm::length(glm::dvec3(p) - center);
        if (d > radius) {
            double grown = (radius + d) * 0.5;
            center += (glm::dvec3(p) - center) * ((grown - radius) / d);
            radius = grown;
        }
    }
    // Float rounding of the centre must not leave a vertex outside.
    s.center = glm::vec3(center);
    double r = 0;
    for (const glm::vec3& p : points)
        r = std::max(r, glm::length(glm::dvec3(p) - glm::dvec3(s.center)));
    s.radius = std::nextafter(static_cast<float>(r), std::numeric_limits<float>::infinity());
    return s;
}

} // namespace kage::geometry
