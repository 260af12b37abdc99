#include "runtime/cutting/CapTriangulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <map>
#include <random>
#include <vector>

using namespace kage::cutting;

namespace {

/** Adds a regular polygon; counter-clockwise unless `clockwise`. */
void addLoop(std::vector<glm::dvec2>& points, std::vector<glm::uvec2>& segments, double radius,
             int sides, bool clockwise, glm::dvec2 centre = {0, 0}) {
    std::uint32_t first = static_cast<std::uint32_t>(points.size());
    for (int i = 0; i < sides; ++i) {
        double a = 2 * 3.14159265358979 * i / sides * (clockwise ? -1 : 1);
        points.push_back(centre + radius * glm::dvec2(std::cos(a), std::sin(a)));
    }
    for (int i = 0; i < sides; ++i)
        segments.emplace_back(first + i, first + (i + 1) % sides);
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
    for (std::uint8_t sides : r.constrainedSides)
        constrained += std::popcount(unsigned(sides));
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

namespace {

/** A star-shaped loop with seeded random radii (a wobbly circle), at a random angle offset. */
void addWobblyLoop(std::vector<glm::dvec2>& points, std::vector<glm::uvec2>& segments,
                   std::mt19937& rng, double radius, double wobble, int sides, bool clockwise,
                   glm::dvec2 centre) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uint32_t first = static_cast<std::uint32_t>(points.size());
    double offset = u(rng);
    for (int i = 0; i < sides; ++i) {
        double a =
            (2 * 3.14159265358979 * (i + 0.3 * u(rng)) / sides + offset) * (clockwise ? -1 : 1);
        double r = radius * (1 + wobble * u(rng));
        points.push_back(centre + r * glm::dvec2(std::cos(a), std::sin(a)));
    }
    for (int i = 0; i < sides; ++i)
        segments.emplace_back(first + i, first + (i + 1) % sides);
}

/** Every side of a cap triangle that is not a segment is locally Delaunay (the point across it
 *  is not strictly inside the triangle's circumcircle), checked in long double. */
std::size_t nonDelaunaySides(const std::vector<glm::dvec2>& p, const CapTriangulator::Result& r) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>
        across; // directed side -> opposite corner
    for (glm::uvec3 t : r.triangles) {
        const std::uint32_t c[3] = {t.x, t.y, t.z};
        for (int k = 0; k < 3; ++k)
            across[{c[k], c[(k + 1) % 3]}] = c[(k + 2) % 3];
    }
    std::size_t bad = 0;
    for (const auto& [side, opposite] : across) {
        auto other = across.find({side.second, side.first});
        if (other == across.end()) continue;
        auto lift = [&](std::uint32_t i, std::uint32_t origin) {
            long double x = (long double)p[i].x - p[origin].x,
                        y = (long double)p[i].y - p[origin].y;
            return std::array<long double, 3>{x, y, x * x + y * y};
        };
        const std::uint32_t d = other->second;
        auto a = lift(side.first, d), b = lift(side.second, d), c = lift(opposite, d);
        long double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                          a[2] * (b[0] * c[1] - b[1] * c[0]);
        long double scale = std::abs(a[2] * b[2]) + std::abs(b[2] * c[2]) + std::abs(a[2] * c[2]);
        if (det > 1e-12L * scale) ++bad;
    }
    return bad;
}

} // namespace

TEST(CapTriangulator, DegenerateGridsAreValidConstrainedDelaunay) {
    // Squares sampled on a grid (a cube cut along its faces): every four neighbours are
    // cocircular and many points collinear, so the CDT is not unique; what must hold is the
    // area, the segments, the local Delaunay property and the triangle count.
    CapTriangulator triangulator;
    for (int sides : {1, 2, 5, 16, 40}) {
        std::vector<glm::dvec2> points;
        std::vector<glm::uvec2> segments;
        auto square = [&](double half, int perSide, bool clockwise) {
            std::uint32_t first = static_cast<std::uint32_t>(points.size());
            std::vector<glm::dvec2> ring;
            for (int i = 0; i < perSide; ++i)
                ring.push_back({-half + 2 * half * i / perSide, -half});
            for (int i = 0; i < perSide; ++i)
                ring.push_back({half, -half + 2 * half * i / perSide});
            for (int i = 0; i < perSide; ++i)
                ring.push_back({half - 2 * half * i / perSide, half});
            for (int i = 0; i < perSide; ++i)
                ring.push_back({-half, half - 2 * half * i / perSide});
            if (clockwise) std::reverse(ring.begin(), ring.end());
            points.insert(points.end(), ring.begin(), ring.end());
            for (std::uint32_t i = 0; i < ring.size(); ++i)
                segments.emplace_back(first + i, first + (i + 1) % ring.size());
        };
        square(2.0, sides * 2, false);
        square(1.0, sides, true);
        CapTriangulator::Result mine;
        triangulator.triangulate(points, segments, mine);
        ASSERT_TRUE(mine.ok) << mine.problem;
        EXPECT_EQ(mine.regionCount, 1u);
        // A polygon with one hole and no added points: as many triangles as points.
        EXPECT_EQ(mine.triangles.size(), points.size()) << sides;
        EXPECT_NEAR(areaOf(points, mine), 16.0 - 4.0, 1e-9) << sides;
        EXPECT_EQ(nonDelaunaySides(points, mine), 0u) << sides;
        std::size_t constrained = 0;
        for (std::uint8_t s : mine.constrainedSides)
            constrained += std::popcount(unsigned(s));
        EXPECT_EQ(constrained, segments.size()) << sides;
    }
}

TEST(CapTriangulator, SegmentsThatCutAcrossTheDelaunayEdgesAreRecovered) {
    // A comb of tall thin teeth: the Delaunay edges run across between the teeth's tops, so
    // most of the long tooth sides need flips to appear.
    std::vector<glm::dvec2> points;
    std::vector<glm::uvec2> segments;
    const int teeth = 40;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.003, 0.003); // no four points cocircular
    auto add = [&](double x, double y) { points.push_back({x + jitter(rng), y + jitter(rng)}); };
    for (int i = 0; i < teeth; ++i) {
        add(i * 0.1, 0.1);
        add(i * 0.1, 5.0);
        add(i * 0.1 + 0.03, 5.0);
        add(i * 0.1 + 0.03, 0.1);
    }
    add(teeth * 0.1, 0.0);
    add(0.0, -0.2);
    for (std::uint32_t i = 0; i < points.size(); ++i)
        segments.emplace_back(i, (i + 1) % points.size());
    CapTriangulator::Result mine;
    CapTriangulator triangulator;
    triangulator.triangulate(points, segments, mine);
    ASSERT_TRUE(mine.ok) << mine.problem;
    EXPECT_EQ(mine.regionCount, 1u);
    EXPECT_EQ(mine.triangles.size(), points.size() - 2);
    std::size_t constrained = 0;
    for (std::uint8_t s : mine.constrainedSides)
        constrained += std::popcount(unsigned(s));
    EXPECT_EQ(constrained, segments.size());
    EXPECT_EQ(nonDelaunaySides(points, mine), 0u);
}

TEST(CapTriangulator, ReusedAcrossInputsOfOtherSizesMatchesAFreshOne) {
    std::mt19937 rng(7);
    CapTriangulator reused;
    for (int sides : {500, 12, 3, 200, 40}) {
        std::vector<glm::dvec2> points;
        std::vector<glm::uvec2> segments;
        addWobblyLoop(points, segments, rng, 1.0, 0.1, sides, false, {0, 0});
        CapTriangulator::Result a, b;
        reused.triangulate(points, segments, a);
        CapTriangulator().triangulate(points, segments, b);
        EXPECT_EQ(a.triangles, b.triangles) << sides;
        EXPECT_EQ(a.constrainedSides, b.constrainedSides) << sides;
    }
}
