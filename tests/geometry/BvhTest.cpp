#include "runtime/geometry/Bvh.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <random>

using namespace kage::geometry;

namespace {

std::optional<RayHit> bruteForce(const Mesh& m, const Ray& ray) {
    std::optional<RayHit> best;
    for (std::uint32_t t = 0; t < m.triangleCount(); ++t) {
        glm::uvec3 f = m.triangle(t);
        auto hit = Bvh::intersect(ray, m.positions[f.x], m.positions[f.y], m.positions[f.z]);
        if (hit && (!best || hit->t < best->t)) {
            best = hit;
            best->triangle = t;
        }
    }
    return best;
}

Mesh scene() {
    Mesh m = makeTorus(1.0f, 0.3f, 40, 20);
    Mesh box = makeBox({0.5f, 2, 0.5f}, 3);
    for (glm::vec3& p : box.positions)
        p += glm::vec3(0.2f, 0.1f, -0.3f); // overlaps the torus
    m.append(box);
    m.append(makeSphere(0.4f, 24, 12));
    return m;
}

} // namespace

TEST(Bounds, BoxAndSphereEncloseEveryVertex) {
    Mesh m = scene();
    Aabb box = computeBounds(m);
    EXPECT_FLOAT_EQ(box.max.x, 1.3f);
    EXPECT_FLOAT_EQ(box.min.y, -0.9f);
    BoundingSphere s = computeBoundingSphere(m);
    for (const glm::vec3& p : m.positions)
        EXPECT_LE(glm::length(p - s.center), s.radius);
    EXPECT_LT(s.radius, glm::length(box.size()) * 0.5f * 1.05f);
    EXPECT_TRUE(computeBounds(Mesh{}).empty());
}

TEST(Bvh, RandomRaysHitWhatBruteForceHits) {
    Mesh m = scene();
    Bvh bvh = Bvh::build(m);
    EXPECT_EQ(bvh.triangleCount(), m.triangleCount());
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        Ray ray;
        ray.origin = {u(rng), u(rng), u(rng)};
        // Some rays aim at the mesh, some anywhere, some along an axis (zero direction parts).
        glm::vec3 target = i % 3 == 0 ? glm::vec3(u(rng), u(rng), u(rng)) * 0.3f
                                      : glm::vec3(u(rng), u(rng), u(rng));
        ray.direction = target - ray.origin;
        if (i % 7 == 0) ray.direction = glm::vec3(0, 0, ray.direction.z);
        if (i % 11 == 0) ray.tMax = 0.5f;
        auto expected = bruteForce(m, ray);
        auto got = bvh.raycast(ray);
        ASSERT_EQ(expected.has_value(), got.has_value()) << "ray " << i;
        EXPECT_EQ(bvh.occluded(ray), expected.has_value());
        if (!expected) continue;
        ++hits;
        EXPECT_EQ(got->t, expected->t) << "ray " << i;
        EXPECT_EQ(got->triangle, expected->triangle) << "ray " << i;
    }
    EXPECT_GT(hits, 1000);
}

TEST(Bvh, PlaneQueryFindsExactlyTheCrossingTriangles) {
    Mesh m = scene();
    Bvh bvh = Bvh::build(m);
    for (Plane plane :
         {Plane::through({0.1f, 0, 0}, glm::normalize(glm::vec3(1, 0.3f, 0.2f))),
          Plane::through({0, 0, 0}, {0, 1, 0}), Plane::through({0, 5, 0}, {0, 1, 0})}) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t t = 0; t < m.triangleCount(); ++t) {
            glm::uvec3 f = m.triangle(t);
            float d0 = plane.signedDistance(m.positions[f.x]),
                  d1 = plane.signedDistance(m.positions[f.y]),
                  d2 = plane.signedDistance(m.positions[f.z]);
            if (!((d0 > 0 && d1 > 0 && d2 > 0) || (d0 < 0 && d1 < 0 && d2 < 0)))
                expected.push_back(t);
        }
        EXPECT_EQ(bvh.trianglesOnPlane(plane), expected);
    }
}

TEST(Bvh, ClosestPointMatchesBruteForceDistance) {
    Mesh m = makeTorus(1.0f, 0.3f, 24, 12);
    Bvh bvh = Bvh::build(m);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (int i = 0; i < 200; ++i) {
        glm::vec3 p(u(rng), u(rng), u(rng));
        ClosestPoint c = bvh.closestPoint(p);
        float brute = std::numeric_limits<float>::infinity();
        for (std::uint32_t t = 0; t < m.triangleCount(); ++t) {
            Mesh one;
            glm::uvec3 f = m.triangle(t);
            Bvh single = Bvh::build([&] {
                Mesh tri;
                tri.positions = {m.positions[f.x], m.positions[f.y], m.positions[f.z]};
                tri.submeshes.push_back({});
                tri.addTriangle(0, 1, 2);
                return tri;
            }());
            brute = std::min(brute, single.closestPoint(p).distance);
        }
        EXPECT_FLOAT_EQ(c.distance, brute);
        EXPECT_NEAR(glm::length(c.point - p), c.distance, 1e-5f);
    }
}

TEST(Bvh, BoxQueryAndEmptyMesh) {
    Mesh m = makeBox({2, 2, 2}, 2);
    Bvh bvh = Bvh::build(m);
    Aabb corner;
    corner.extend({0.9f, 0.9f, 0.9f});
    corner.extend({1.5f, 1.5f, 1.5f});
    EXPECT_EQ(bvh.trianglesInBox(corner).size(), 6u); // one quad (2 triangles) on each of 3 faces
    Bvh empty = Bvh::build(Mesh{});
    EXPECT_FALSE(empty.raycast({}));
    EXPECT_TRUE(empty.trianglesOnPlane({}).empty());
    EXPECT_TRUE(std::isinf(empty.closestPoint({0, 0, 0}).distance));
}
