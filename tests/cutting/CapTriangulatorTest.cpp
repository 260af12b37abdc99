#include "runtime/cutting/CapTriangulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace kage::cutting;

namespace {

/** Adds a regular polygon; counter-clockwise unless `clockwise`. */
void addLoop(std::vector<glm::dvec2>& points, std::vector<glm::uvec2>& segments, double radius, int sides, bool clockwise,
             glm::dvec2 centre = {0, 0}) {
    std::uint32_t first = static_cast<std::uint32_t>(points.size());
    for (int i = 0; i < sides; ++i) {
        double a = 2 * 3.14159265358979 * i / sides * (clockwise ? -1 : 1);
        points.push_back(centre + radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
    for (int i = 0; i < sides; ++i) segments.emplace_back(first + i, first + (i + 1) % sides);
}

double areaOf(const std::vector<glm::dvec2>& p, const CapTriangulator::Result& r) {
    double a = 0;
    for (glm::uvec3 t : r.triangles) {
        glm::dvec2 u = p[t.y] - p[t.x], v = p[t.z] - p[t.x];
        double signedArea = 0.5 * (u.x * v.y - u.y * v.x);
        EXPECT_GT(signedArea, 0.0);
        a += signedArea;
    }
    return a;
}

} // namespace

TEST(CapTriangulator, NestedLoopsBecomeHoles) {
    std::vector<glm::dvec2> points;
    std::vector<glm::uvec2> segments;
    addLoop(points, segments, 3.0, 32, false);
    addLoop(points, segments, 2.5, 32, true);
    addLoop(points, segments, 2.0, 32, false);
    addLoop(points, segments, 1.5, 32, true);
    addLoop(points, segments, 1.0, 32, false);
    addLoop(points, segments, 0.5, 32, true);
    CapTriangulator triangulator;
    CapTriangulator::Result r;
    triangulator.triangulate(points, segments, r);
    ASSERT_TRUE(r.ok) << r.problem;
    EXPECT_EQ(r.regionCount, 3u);
    double ring = 0.5 * 32 * std::sin(2 * 3.14159265358979 / 32);
    EXPECT_NEAR(areaOf(points, r), ring * (9 - 6.25 + 4 - 2.25 + 1 - 0.25), 1e-9);
    ASSERT_EQ(r.triangleRegion.size(), r.triangles.size());
    // Every boundary segment is a constrained side of exactly one cap triangle.
    std::size_t constrained = 0;
    for (std::uint8_t sides : r.constrainedSides) constrained += std::popcount(unsigned(sides));
    EXPECT_EQ(constrained, segments.size());
}

TEST(CapTriangulator, SeparateDiscsAreSeparateRegions) {
    std::vector<glm::dvec2> points;
    std::vector<glm::uvec2> segments;
    addLoop(points, segments, 1.0, 12, false, {-3, 0});
    addLoop(points, segments, 1.0, 12, false, {3, 0});
    CapTriangulator::Result r;
    CapTriangulator().triangulate(points, segments, r);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.regionCount, 2u);
    EXPECT_EQ(r.triangles.size(), 20u);
    EXPECT_NE(r.triangleRegion.front(), r.triangleRegion.back());
}

TEST(CapTriangulator, CrossingOrCoincidentLoopsAreReported) {
    std::vector<glm::dvec2> points;
    std::vector<glm::uvec2> segments;
    addLoop(points, segments, 1.0, 4, false, {0, 0});
    addLoop(points, segments, 1.0, 4, false, {0.5, 0.3});
    CapTriangulator::Result r;
    CapTriangulator().triangulate(points, segments, r);
    EXPECT_FALSE(r.ok);
    EXPECT_FALSE(r.problem.empty());
    std::vector<glm::dvec2> same = {{0, 0}, {1, 0}, {0, 1}, {0, 0}};
    std::vector<glm::uvec2> tri = {{0, 1}, {1, 2}, {2, 3}};
    CapTriangulator().triangulate(same, tri, r);
    EXPECT_FALSE(r.ok);
}
