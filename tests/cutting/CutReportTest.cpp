// The report of a cut matches the meshes it gives: nested shells facing one way, inputs that
// are not consistently oriented, inside out or self-intersecting, and meshes far from the
// origin. Each piece is checked as it reads back (its own Topology and signed volume).

#include "tests/cutting/CutCorpus.h"

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/Bounds.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace kage;
using namespace kage::cutting;

namespace {

/** "" when every piece's `closed` and `volume` are those of its mesh, else the first mismatch. */
std::string reportMatchesMeshes(const CutResult& r) {
    if (!r.ok) return "cut failed: " + r.error;
    for (std::size_t i = 0; i < r.pieces.size(); ++i) {
        const CutPiece& p = r.pieces[i];
        const geometry::Topology& t = p.mesh.topology();
        const bool solid = t.isClosed() && t.isConsistentlyOriented();
        if (p.closed != solid)
            return "piece " + std::to_string(i) + " reported " + (p.closed ? "closed" : "open") +
                   ", its mesh is " + (solid ? "closed and oriented" : "not");
        // Relative to the piece's own centre: accurate far from the origin too.
        const double volume =
            computeMassProperties(p.mesh, glm::dvec3(geometry::computeBounds(p.mesh).center()))
                .volume;
        if (p.closed && std::abs(volume - p.volume) > 1e-9 + 1e-6 * std::abs(volume))
            return "piece " + std::to_string(i) + " reports volume " + std::to_string(p.volume) +
                   ", its mesh has " + std::to_string(volume);
    }
    return {};
}

geometry::Mesh translated(geometry::Mesh m, const glm::dvec3& by) {
    for (glm::vec3& p : m.positions)
        p = glm::vec3(glm::dvec3(p) + by);
    return m;
}

/** A cube in a cube, both facing outward (the `ogre` case: an eye inside a head). */
geometry::Mesh cubeInCube() {
    geometry::Mesh m = geometry::makeBox({2.0f, 2.0f, 2.0f}, 1);
    m.append(geometry::makeBox({1.0f, 1.0f, 1.0f}, 1));
    return m;
}

} // namespace

TEST(CutReport, NestedShellsFacingOneWayAreCappedByTheirNesting) {
    PlaneCutter cutter;
    geometry::Mesh nested = cubeInCube();
    const double input = geometry::signedVolume(nested); // 8 + 1: each shell counts
    for (double y : {0.1, -0.3, 0.45}) {
        CutPlane plane{{0.0, y, 0.0}, {0.1, 1.0, 0.05}};
        CutResult r = cutter.cut(nested, plane);
        ASSERT_TRUE(r.ok) << r.error;
        EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
        ASSERT_EQ(r.pieces.size(), 2u) << "each side's inner and outer half are one piece";
        double sum = 0;
        for (const CutPiece& p : r.pieces) {
            EXPECT_TRUE(p.closed);
            sum += p.volume;
        }
        EXPECT_EQ(reportMatchesMeshes(r), "") << "y " << y;
        EXPECT_NEAR(sum, input, 1e-6 * input);
    }
    // Three shells one in another, and a cavity inside the innermost: winding 1, 2, 3, 2.
    geometry::Mesh deep = cubeInCube();
    deep.append(geometry::makeBox({0.6f, 0.6f, 0.6f}, 1));
    deep.append(corpus::flipped(geometry::makeBox({0.3f, 0.3f, 0.3f}, 1)));
    CutResult r = cutter.cut(deep, {{0.0, 0.02, 0.0}, {0.0, 1.0, 0.0}});
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.pieces.size(), 2u);
    EXPECT_EQ(reportMatchesMeshes(r), "");
    EXPECT_NEAR(r.pieces[0].volume + r.pieces[1].volume, geometry::signedVolume(deep), 1e-6);
}

TEST(CutReport, InconsistentlyOrientedInputIsWarnedWithATriangle) {
    geometry::Mesh sphere = geometry::makeSphere(0.5f, 24, 16);
    // Flip one triangle on the equator band, where the planes below cut it or pass it by.
    const std::size_t flippedTriangle = sphere.triangleCount() / 2;
    std::swap(sphere.indices[3 * flippedTriangle + 1], sphere.indices[3 * flippedTriangle + 2]);
    ASSERT_FALSE(sphere.topology().isConsistentlyOriented());
    PlaneCutter cutter;
    std::size_t openPieces = 0;
    for (const CutPlane& plane : corpus::randomPlanes(sphere, 30, 3)) {
        CutResult r = cutter.cut(sphere, plane);
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_FALSE(r.warnings.empty());
        EXPECT_NE(r.warnings.front().find("not consistently oriented: triangles"),
                  std::string::npos)
            << r.warnings.front();
        EXPECT_EQ(reportMatchesMeshes(r), "");
        for (const CutPiece& p : r.pieces)
            openPieces += !p.closed;
    }
    EXPECT_GT(openPieces, 0u) << "the pieces holding the flipped triangle are open";
}

TEST(CutReport, SelfIntersectingInputIsWarnedWithAPlace) {
    // Two spheres overlapping: the cut loops cross in the plane.
    geometry::Mesh both = geometry::makeSphere(0.5f, 24, 16);
    both.append(translated(geometry::makeSphere(0.5f, 24, 16), {0.5, 0.0, 0.0}));
    PlaneCutter cutter;
    CutResult r = cutter.cut(both, {{0.0, 0.05, 0.0}, {0.0, 1.0, 0.0}});
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.front().find("cross"), std::string::npos) << r.warnings.front();
    EXPECT_NE(r.warnings.front().find(" at ("), std::string::npos) << r.warnings.front();
    EXPECT_NE(r.warnings.front().find("input triangle "), std::string::npos) << r.warnings.front();
    for (const CutPiece& p : r.pieces)
        EXPECT_FALSE(p.closed);
    EXPECT_EQ(reportMatchesMeshes(r), "");
}

TEST(CutReport, InsideOutShellIsWarnedAndLeftOpen) {
    geometry::Mesh inside = corpus::flipped(geometry::makeSphere(0.5f, 24, 16));
    PlaneCutter cutter;
    CutResult r = cutter.cut(inside, {{0.0, 0.1, 0.0}, {0.0, 1.0, 0.0}});
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.front().find("inside out"), std::string::npos) << r.warnings.front();
    for (const CutPiece& p : r.pieces)
        EXPECT_FALSE(p.closed);
    EXPECT_EQ(reportMatchesMeshes(r), "");
}

// The corpus moved to 1e5 (float spacing 2^-7) cuts as the same float mesh does at the origin:
// every piece closed, volumes adding up to the input's, the same pieces (but those smaller than
// a few float spacings across, which 32-bit positions there cannot tell apart).
TEST(CutReport, FarFromTheOriginCutsAsAtTheOrigin) {
    const glm::dvec3 offset(1e5, 1e5, -1e5);
    const double spacing = 0x1p-7;
    const double smallest = std::pow(4 * spacing, 3);
    PlaneCutter cutter;
    std::uint32_t seed = 11;
    for (const corpus::Case& c : corpus::corpus()) {
        if (!c.closed) continue;
        const geometry::Mesh far = translated(c.mesh, offset);
        const geometry::Mesh near = translated(far, -offset); // exactly far's floats, moved
        ASSERT_TRUE(far.topology().isClosed()) << c.name;
        const double input = computeMassProperties(far, offset).volume;
        for (const CutPlane& plane : corpus::randomPlanes(near, 20, seed++)) {
            CutResult atOrigin = cutter.cut(near, plane);
            CutResult moved = cutter.cut(far, {plane.point + offset, plane.normal});
            ASSERT_TRUE(moved.ok) << c.name << ": " << moved.error;
            ASSERT_EQ(reportMatchesMeshes(moved), "") << c.name;
            double sum = 0, capArea = 0;
            std::size_t countFar = 0, countNear = 0;
            for (const CutPiece& p : moved.pieces) {
                EXPECT_TRUE(p.closed) << c.name;
                sum += p.volume;
                capArea += p.capArea;
                countFar += p.volume > smallest;
            }
            for (const CutPiece& p : atOrigin.pieces)
                countNear += p.volume > smallest;
            EXPECT_EQ(countFar, countNear) << c.name;
            // Cut points move by at most a float spacing when written.
            EXPECT_NEAR(sum, input, 1e-9 + capArea * spacing) << c.name;
        }
    }
}

TEST(CutReport, PastTheDocumentedRangeTheCutIsRefused) {
    const geometry::Mesh sphere = translated(geometry::makeSphere(0.5f, 24, 16), {1e6, 0, 0});
    CutResult r = PlaneCutter().cut(sphere, {{1e6, 0.1, 0.0}, {0.0, 1.0, 0.0}});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("too far from the origin for its size"), std::string::npos) << r.error;
}

TEST(CutReport, APlanePointFarAlongThePlaneGivesTheSameVolumes) {
    // The same plane, its point given near the mesh and 1e7 away along the plane: the sums are
    // in the mesh's frame, so the figures agree.
    const geometry::Mesh sphere = geometry::makeSphere(0.5f, 24, 16);
    PlaneCutter cutter;
    CutResult nearPoint = cutter.cut(sphere, {{0.0, 0.1, 0.0}, {0.0, 1.0, 0.0}});
    CutResult farPoint = cutter.cut(sphere, {{1e7, 0.1, -1e7}, {0.0, 1.0, 0.0}});
    ASSERT_TRUE(farPoint.ok) << farPoint.error;
    ASSERT_EQ(farPoint.pieces.size(), nearPoint.pieces.size());
    for (std::size_t i = 0; i < farPoint.pieces.size(); ++i) {
        EXPECT_NEAR(farPoint.pieces[i].volume, nearPoint.pieces[i].volume, 1e-12) << i;
        EXPECT_NEAR(glm::length(farPoint.pieces[i].centerOfMass - nearPoint.pieces[i].centerOfMass),
                    0.0, 1e-9)
            << i;
    }
    EXPECT_EQ(reportMatchesMeshes(farPoint), "");
}
