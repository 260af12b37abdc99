// PlaneCutter on the test corpus: every piece closed, manifold, consistently oriented, volumes
// adding up, caps facing out with UVs in their rectangle, for random and adversarial planes.

#include "tests/cutting/CutChecks.h"
#include "tests/cutting/CutCorpus.h"

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace kage;
using namespace kage::cutting;

namespace {

double regularPolygonArea(int sides, double radius) {
    return 0.5 * sides * std::sin(2 * 3.14159265358979323846 / sides) * radius * radius;
}

double capArea(const CutResult& r, CutSide side) {
    double a = 0;
    for (const CutPiece& p : r.pieces)
        if (p.side == side) a += p.capArea;
    return a;
}

std::size_t countSide(const CutResult& r, CutSide side) {
    std::size_t c = 0;
    for (const CutPiece& p : r.pieces)
        c += p.side == side;
    return c;
}

} // namespace

TEST(PlaneCutter, CorpusRandomAndAdversarialPlanes) {
    PlaneCutter cutter;
    std::uint32_t seed = 1;
    for (const corpus::Case& c : corpus::corpus()) {
        ASSERT_EQ(c.mesh.topology().isClosed(), c.closed) << c.name;
        std::vector<CutPlane> planes = corpus::randomPlanes(c.mesh, 200, seed++);
        std::vector<CutPlane> adversarial = corpus::adversarialPlanes(c.mesh, seed++);
        planes.insert(planes.end(), adversarial.begin(), adversarial.end());
        std::size_t cuts = 0;
        for (std::size_t i = 0; i < planes.size(); ++i) {
            CutResult r = cutter.cut(c.mesh, planes[i]);
            std::string problem = checks::checkCut(c.mesh, planes[i], r);
            ASSERT_EQ(problem, "")
                << c.name << " plane " << i << " point " << planes[i].point.x << ","
                << planes[i].point.y << "," << planes[i].point.z << " normal " << planes[i].normal.x
                << "," << planes[i].normal.y << "," << planes[i].normal.z;
            if (!r.cut) {
                ASSERT_EQ(r.pieces.size(), 1u);
                EXPECT_TRUE(checks::sameMesh(r.pieces[0].mesh, c.mesh));
            }
            cuts += r.cut;
        }
        EXPECT_GT(cuts, planes.size() / 2) << c.name << ": most planes should cut";
    }
}

TEST(PlaneCutter, SameInputGivesIdenticalOutput) {
    geometry::Mesh mesh = corpus::characterLike(40, 21);
    PlaneCutter reused;
    for (const CutPlane& plane : corpus::randomPlanes(mesh, 30, 99)) {
        reused.cut(mesh, corpus::randomPlanes(mesh, 1, 7)[0]); // scratch state from another cut
        CutResult a = reused.cut(mesh, plane);
        CutResult b = PlaneCutter().cut(mesh, plane);
        ASSERT_EQ(a.pieces.size(), b.pieces.size());
        for (std::size_t i = 0; i < a.pieces.size(); ++i) {
            EXPECT_TRUE(checks::sameMesh(a.pieces[i].mesh, b.pieces[i].mesh));
            EXPECT_EQ(a.pieces[i].volume, b.pieces[i].volume);
        }
    }
}

TEST(PlaneCutter, UnusedVerticesGoToNoPiece) {
    // Vertices no triangle uses, and one used only by a degenerate triangle, off the plane on
    // both sides: the pieces are those of the clean mesh and every piece vertex is used.
    geometry::Mesh clean = geometry::makeTorus(1.0f, 0.3f, 24, 12);
    geometry::Mesh mesh = clean;
    const std::uint32_t first = static_cast<std::uint32_t>(mesh.positions.size());
    for (glm::vec3 p :
         {glm::vec3(0.0f, 0.5f, 3.0f), glm::vec3(0.0f, -0.5f, 3.0f), glm::vec3(2.0f, 0.2f, 0.0f)}) {
        mesh.positions.push_back(p);
        mesh.normals.push_back({0, 1, 0});
        mesh.tangents.push_back({1, 0, 0, 1});
        mesh.uv0.push_back({0.5f, 0.5f});
    }
    mesh.addTriangle(first + 2, first + 2, mesh.indices[0]); // degenerate: welds to two points
    const CutPlane plane{{0.0, 0.0, 0.0}, {0.1, 1.0, 0.05}};
    CutResult withSpare = PlaneCutter().cut(mesh, plane);
    CutResult expected = PlaneCutter().cut(clean, plane);
    ASSERT_EQ(checks::checkCut(mesh, plane, withSpare), "");
    ASSERT_EQ(withSpare.pieces.size(), expected.pieces.size());
    for (std::size_t i = 0; i < expected.pieces.size(); ++i) {
        const geometry::Mesh& piece = withSpare.pieces[i].mesh;
        std::vector<char> used(piece.positions.size(), 0);
        for (std::uint32_t v : piece.indices)
            used[v] = 1;
        EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "piece " << i;
        EXPECT_EQ(piece.positions.size(), expected.pieces[i].mesh.positions.size());
        EXPECT_EQ(piece.triangleCount(), expected.pieces[i].mesh.triangleCount());
        EXPECT_NEAR(withSpare.pieces[i].volume, expected.pieces[i].volume, 1e-12);
    }
}

TEST(PlaneCutter, OneCutterAcrossMeshesAndErrorsMatchesFreshOnes) {
    // The cutter keeps dense lookups (per edge, point and triangle) and per-vertex scratch between
    // cuts and resets only what a cut touched: a larger mesh and a refused input cut in between
    // must leave nothing behind.
    geometry::Mesh big = geometry::makeTorus(1.0f, 0.3f, 96, 48);
    geometry::Mesh bad = geometry::makeBox();
    bad.indices[4] = 1000;
    PlaneCutter reused;
    std::uint32_t seed = 500;
    for (const corpus::Case& c : corpus::corpus()) {
        std::vector<CutPlane> planes = corpus::randomPlanes(c.mesh, 6, seed++);
        std::vector<CutPlane> adversarial = corpus::adversarialPlanes(c.mesh, seed++);
        planes.insert(planes.end(), adversarial.begin(), adversarial.end());
        for (std::size_t k = 0; k < planes.size(); ++k) {
            ASSERT_TRUE(reused.cut(big, corpus::randomPlanes(big, 1, seed++)[0]).ok);
            ASSERT_FALSE(reused.cut(bad, bad.topology(), {{0, 0, 0}, {0, 1, 0}}).ok);
            CutResult a = reused.cut(c.mesh, planes[k]);
            CutResult b = PlaneCutter().cut(c.mesh, planes[k]);
            ASSERT_EQ(a.ok, b.ok) << c.name << " plane " << k;
            ASSERT_EQ(a.pieces.size(), b.pieces.size()) << c.name << " plane " << k;
            EXPECT_EQ(a.capLoops, b.capLoops) << c.name << " plane " << k;
            for (std::size_t i = 0; i < a.pieces.size(); ++i) {
                EXPECT_TRUE(checks::sameMesh(a.pieces[i].mesh, b.pieces[i].mesh))
                    << c.name << " plane " << k;
                EXPECT_EQ(a.pieces[i].volume, b.pieces[i].volume) << c.name << " plane " << k;
                EXPECT_EQ(a.pieces[i].centerOfMass, b.pieces[i].centerOfMass)
                    << c.name << " plane " << k;
            }
        }
    }
}

TEST(PlaneCutter, TorusAcrossTheRingGivesAnnulusCaps) {
    geometry::Mesh torus = geometry::makeTorus(1.0f, 0.3f, 32, 16);
    CutResult r = PlaneCutter().cut(torus, {{0, 0, 0}, {0, 1, 0}});
    ASSERT_EQ(checks::checkCut(torus, {{0, 0, 0}, {0, 1, 0}}, r), "");
    ASSERT_TRUE(r.cut);
    EXPECT_EQ(r.pieces.size(), 2u);
    EXPECT_EQ(r.capLoops, 2u);
    EXPECT_EQ(r.holes, 1u);
    // The plane runs through the vertex rings at radius R + r and R - r: a polygonal annulus.
    double expected = regularPolygonArea(32, 1.3) - regularPolygonArea(32, 0.7);
    EXPECT_NEAR(capArea(r, CutSide::Below), expected, 1e-5 * expected);
    EXPECT_NEAR(capArea(r, CutSide::Above), expected, 1e-5 * expected);
    EXPECT_NEAR(r.pieces[0].volume, r.pieces[1].volume, 1e-6);
}

TEST(PlaneCutter, TorusThroughTheHoleGivesTwoDiscs) {
    geometry::Mesh torus = geometry::makeTorus(1.0f, 0.3f, 32, 16);
    CutPlane plane{{0, 0, 0}, {1, 0, 0.01}};
    CutResult r = PlaneCutter().cut(torus, plane);
    ASSERT_EQ(checks::checkCut(torus, plane, r), "");
    EXPECT_EQ(r.pieces.size(), 2u);
    EXPECT_EQ(r.capLoops, 2u);
    EXPECT_EQ(r.holes, 0u);
    for (const CutPiece& p : r.pieces)
        EXPECT_TRUE(p.hasCap);
    // Through the hole off the axis: the ring is crossed twice and a short arc comes off.
    CutPlane side{{0.5, 0, 0}, {1, 0, 0}};
    CutResult s = PlaneCutter().cut(torus, side);
    ASSERT_EQ(checks::checkCut(torus, side, s), "");
    EXPECT_EQ(s.pieces.size(), 2u);
    EXPECT_EQ(s.capLoops, 2u);
    EXPECT_EQ(s.pieces[0].capTriangleCount, s.pieces[1].capTriangleCount); // one cap, mirrored
    EXPECT_LT(s.pieces[0].volume, s.pieces[1].volume);                     // above: the short arc
    // Beyond the hole: one long band of cross-section.
    CutPlane band{{0.8, 0, 0}, {1, 0, 0}};
    CutResult b = PlaneCutter().cut(torus, band);
    ASSERT_EQ(checks::checkCut(torus, band, b), "");
    EXPECT_EQ(b.pieces.size(), 2u);
    EXPECT_EQ(b.capLoops, 1u);
}

TEST(PlaneCutter, TubeAcrossAndLengthwise) {
    geometry::Mesh tube = geometry::makeTube(0.5f, 0.3f, 1.0f, 32, 3);
    CutPlane across{{0, 0.1, 0}, {0, 2, 0}};
    CutResult a = PlaneCutter().cut(tube, across);
    ASSERT_EQ(checks::checkCut(tube, across, a), "");
    EXPECT_EQ(a.pieces.size(), 2u);
    EXPECT_EQ(a.holes, 1u);
    double expected = regularPolygonArea(32, 0.5) - regularPolygonArea(32, 0.3);
    EXPECT_NEAR(a.pieces[0].capArea, expected, 1e-5 * expected);
    EXPECT_NEAR(a.pieces[0].volume,
                0.4 * 0.5 * (regularPolygonArea(32, 0.5) - regularPolygonArea(32, 0.3)) / 0.5,
                1e-5);

    CutPlane lengthwise{{0, 0, 0}, {1, 0, 0}};
    CutResult l = PlaneCutter().cut(tube, lengthwise);
    ASSERT_EQ(checks::checkCut(tube, lengthwise, l), "");
    EXPECT_EQ(l.pieces.size(), 2u);
    EXPECT_EQ(l.capLoops, 2u); // the two walls
    EXPECT_EQ(l.holes, 0u);
    EXPECT_NEAR(l.pieces[0].capArea, 2 * 0.2 * 1.0, 1e-5);
}

TEST(PlaneCutter, HollowBoxShellsJoinThroughTheirCap) {
    geometry::Mesh box = corpus::hollowBox();
    ASSERT_EQ(box.topology().componentCount(), 2u);
    CutPlane plane{{0, 0.1, 0}, {0, 1, 0}};
    CutResult r = PlaneCutter().cut(box, plane);
    ASSERT_EQ(checks::checkCut(box, plane, r), "");
    EXPECT_EQ(r.pieces.size(), 2u); // not four: the annulus joins the outer and the inner shell
    EXPECT_EQ(r.holes, 1u);
    EXPECT_NEAR(r.pieces[0].capArea, 1.0 - 0.36, 1e-5);
    // Along the inner shell's top face (which faces down, into the cavity).
    CutPlane inner{{0, 0.3, 0}, {0, 1, 0}};
    CutResult f = PlaneCutter().cut(box, inner);
    ASSERT_EQ(checks::checkCut(box, inner, f), "");
    EXPECT_EQ(f.pieces.size(), 2u);
    EXPECT_NEAR(f.pieces[0].volume, 0.2 * 1.0 * 1.0, 1e-5); // the solid lid above the cavity
    // A plane that misses the inner shell: the cavity stays inside the piece around it.
    CutPlane outer{{0.4, 0, 0}, {1, 0, 0}};
    CutResult o = PlaneCutter().cut(box, outer);
    ASSERT_EQ(checks::checkCut(box, outer, o), "");
    ASSERT_EQ(o.pieces.size(), 2u);
    EXPECT_NEAR(o.pieces[0].volume, 0.1, 1e-5);
    EXPECT_NEAR(o.pieces[1].volume, 0.9 - 0.216, 1e-5);
    EXPECT_EQ(o.pieces[1].mesh.topology().componentCount(), 2u);
}

TEST(PlaneCutter, ThreeNestedTubes) {
    geometry::Mesh tubes = corpus::nestedTubes();
    CutPlane plane{{0, 0.05, 0}, {0, 1, 0}};
    CutResult r = PlaneCutter().cut(tubes, plane);
    ASSERT_EQ(checks::checkCut(tubes, plane, r), "");
    EXPECT_EQ(r.pieces.size(), 6u);
    EXPECT_EQ(r.capLoops, 6u);
    EXPECT_EQ(r.holes, 3u);
    EXPECT_EQ(countSide(r, CutSide::Above), 3u);
    double expected = 0;
    for (auto [o, i] : {std::pair{1.0, 0.85}, {0.7, 0.55}, {0.4, 0.25}})
        expected += regularPolygonArea(24, o) - regularPolygonArea(24, i);
    EXPECT_NEAR(capArea(r, CutSide::Above), expected, 1e-5 * expected);
}

TEST(PlaneCutter, SphereThroughAVertexRing) {
    geometry::Mesh sphere = geometry::makeSphere(0.5f, 24, 16);
    CutPlane plane{{0, 0, 0}, {0, 1, 0}};
    CutResult r = PlaneCutter().cut(sphere, plane);
    ASSERT_EQ(checks::checkCut(sphere, plane, r), "");
    EXPECT_EQ(r.pieces.size(), 2u);
    double expected = regularPolygonArea(24, 0.5);
    EXPECT_NEAR(r.pieces[0].capArea, expected, 1e-5 * expected);
    EXPECT_NEAR(r.pieces[0].volume, r.pieces[1].volume, 1e-6);
}

TEST(PlaneCutter, CubeFacePlanesTangentsAndDiagonals) {
    geometry::Mesh cube = geometry::makeBox({1, 1, 1}, 1);
    PlaneCutter cutter;
    for (CutPlane face : {CutPlane{{0.5, 0, 0}, {1, 0, 0}}, CutPlane{{0.5, 0, 0}, {-1, 0, 0}},
                          CutPlane{{0, -0.5, 0}, {0, 1, 0}}, CutPlane{{0.5, 0.5, 0}, {1, 1, 0}},
                          CutPlane{{0.5, 0.5, 0.5}, {1, 1, 1}}}) {
        CutResult r = cutter.cut(cube, face);
        ASSERT_EQ(checks::checkCut(cube, face, r), "");
        EXPECT_FALSE(r.cut); // along a face, or touching an edge or a corner: nothing to cut
        ASSERT_EQ(r.pieces.size(), 1u);
        EXPECT_NEAR(r.pieces[0].volume, 1.0, 1e-6);
    }
    CutPlane diagonal{{0, 0, 0}, {1, -1, 0}};
    CutResult d = cutter.cut(cube, diagonal);
    ASSERT_EQ(checks::checkCut(cube, diagonal, d), "");
    EXPECT_EQ(d.pieces.size(), 2u);
    EXPECT_NEAR(d.pieces[0].capArea, std::sqrt(2.0), 1e-5);
    EXPECT_NEAR(d.pieces[0].volume, 0.5, 1e-6);
    CutPlane throughThree{{0.5, -0.5, -0.5}, {1, 1, 1}}; // through three corners: a triangle cap
    CutResult t = cutter.cut(cube, throughThree);
    ASSERT_EQ(checks::checkCut(cube, throughThree, t), "");
    EXPECT_EQ(t.pieces.size(), 2u);
    EXPECT_NEAR(t.pieces[0].capArea, std::sqrt(3.0) / 2.0, 1e-5);
    EXPECT_NEAR(t.pieces[1].volume, 1.0 / 6.0, 1e-6);
}

TEST(PlaneCutter, MissingPlaneIsANoOp) {
    geometry::Mesh torus = geometry::makeTorus();
    CutResult r = PlaneCutter().cut(torus, {{0, 5, 0}, {0, 1, 0}});
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.cut);
    ASSERT_EQ(r.pieces.size(), 1u);
    EXPECT_TRUE(checks::sameMesh(r.pieces[0].mesh, torus));
    EXPECT_EQ(r.pieces[0].side, CutSide::Below);
    EXPECT_NEAR(r.pieces[0].mass, 1.0, 1e-12);
}

TEST(PlaneCutter, OpenMeshIsCutAndOnlyClosedLoopsCapped) {
    geometry::Mesh open = corpus::openSphere();
    ASSERT_FALSE(open.topology().isClosed());
    CutPlane lengthwise{{0, 0, 0}, {1, 0, 0}}; // runs through the hole: the cut curve is a chain
    CutResult r = PlaneCutter().cut(open, lengthwise);
    ASSERT_EQ(checks::checkCut(open, lengthwise, r), "");
    EXPECT_TRUE(r.cut);
    EXPECT_EQ(r.openChains, 1u);
    EXPECT_EQ(r.capLoops, 0u);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.back().find("open"), std::string::npos);
    CutPlane across{{0, -0.1, 0}, {0, 1, 0}}; // below the hole: a closed loop, capped
    CutResult a = PlaneCutter().cut(open, across);
    ASSERT_EQ(checks::checkCut(open, across, a), "");
    EXPECT_EQ(a.capLoops, 1u);
    EXPECT_EQ(a.openChains, 0u);
    ASSERT_EQ(a.pieces.size(), 2u);
    EXPECT_FALSE(a.pieces[0].closed); // the top keeps the hole
    EXPECT_TRUE(a.pieces[1].closed);  // the bottom bowl is capped shut
}

TEST(PlaneCutter, NonManifoldAndBadInputGiveErrors) {
    geometry::Mesh fin = geometry::makeBox({1, 1, 1}, 1, {.uvSeams = false});
    // A fin on one of the box's edges: that edge now has three triangles.
    glm::uvec3 f = fin.triangle(0);
    fin.positions.push_back({3, 3, 3});
    fin.addTriangle(f.x, f.y, static_cast<std::uint32_t>(fin.positions.size() - 1));
    fin.normals.push_back({0, 1, 0});
    CutResult r = PlaneCutter().cut(fin, {{0, 0, 0}, {0, 1, 0}});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("non-manifold edge"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("3 triangles"), std::string::npos) << r.error;

    geometry::Mesh cube = geometry::makeBox();
    EXPECT_FALSE(PlaneCutter().cut(cube, {{0, 0, 0}, {0, 0, 0}}).ok);
    geometry::Mesh nan = cube;
    nan.positions[0].x = std::nanf("");
    EXPECT_FALSE(PlaneCutter().cut(nan, {{0, 0, 0}, {0, 1, 0}}).ok);
    geometry::Mesh bad = cube;
    bad.indices[4] = 1000;
    EXPECT_FALSE(PlaneCutter().cut(bad, bad.topology(), {{0, 0, 0}, {0, 1, 0}}).ok);
    EXPECT_FALSE(PlaneCutter().cut(geometry::Mesh{}, {{0, 0, 0}, {0, 1, 0}}).ok);
}

TEST(PlaneCutter, MassFixedPointAndCapCentre) {
    geometry::Mesh cube = geometry::makeBox({1, 1, 1}, 2);
    CutOptions options;
    options.mass = 8.0;
    options.fixedPoint = glm::dvec3(0.5, -0.5, 0.5); // a bottom corner
    CutPlane plane{{0, 0.25, 0}, {0, 1, 0}};
    CutResult r = PlaneCutter().cut(cube, plane, options);
    ASSERT_EQ(checks::checkCut(cube, plane, r, options), "");
    ASSERT_EQ(r.pieces.size(), 2u);
    EXPECT_EQ(r.pieces[0].side, CutSide::Above);
    EXPECT_NEAR(r.pieces[0].volume, 0.25, 1e-6);
    EXPECT_NEAR(r.pieces[0].mass, 2.0, 1e-6);
    EXPECT_NEAR(r.pieces[1].mass, 6.0, 1e-6);
    EXPECT_NEAR(r.pieces[0].centerOfMass.y, 0.375, 1e-6);
    EXPECT_NEAR(r.pieces[1].centerOfMass.y, -0.125, 1e-6);
    EXPECT_FALSE(r.pieces[0].holdsFixedPoint);
    EXPECT_TRUE(r.pieces[1].holdsFixedPoint);
    EXPECT_NEAR(r.pieces[0].capCenter.y, 0.25, 1e-6);
    EXPECT_NEAR(glm::length(glm::dvec2(r.pieces[0].capCenter.x, r.pieces[0].capCenter.z)), 0.0,
                1e-6);
    EXPECT_NEAR(r.pieces[0].bounds.min.y, 0.25f, 1e-6f);

    // Two pieces on the fixed point's side whose boxes overlap: the winding number decides.
    geometry::Mesh tubes = corpus::nestedTubes();
    CutOptions inner;
    inner.fixedPoint = glm::dvec3(0.0, -0.5, 0.325); // inside the wall of the innermost tube
    CutPlane across{{0, 0.05, 0}, {0, 1, 0}};
    CutResult t = PlaneCutter().cut(tubes, across, inner);
    std::size_t holders = 0;
    for (const CutPiece& p : t.pieces)
        if (p.holdsFixedPoint) {
            ++holders;
            EXPECT_EQ(p.side, CutSide::Below);
            EXPECT_LT(p.bounds.max.x, 0.45f);
        }
    EXPECT_EQ(holders, 1u);
}

TEST(PlaneCutter, WorldPlaneThroughTheObjectTransform) {
    geometry::Mesh cube = geometry::makeBox({1, 1, 1}, 1);
    glm::dmat4 objectToWorld(1.0);
    objectToWorld = glm::translate(objectToWorld, glm::dvec3(10, 2, -3));
    objectToWorld = glm::rotate(objectToWorld, 0.7, glm::dvec3(0, 0, 1));
    objectToWorld = glm::scale(objectToWorld, glm::dvec3(2, 1, 1));
    // The world plane through the object's point (0.25, 0, 0) with the object's x axis as normal.
    glm::dvec3 worldPoint = glm::dvec3(objectToWorld * glm::dvec4(0.25, 0, 0, 1));
    glm::dvec3 worldNormal = glm::normalize(
        glm::transpose(glm::inverse(glm::dmat3(objectToWorld))) * glm::dvec3(1, 0, 0));
    CutPlane plane = CutPlane::fromWorld(worldPoint, worldNormal, objectToWorld);
    EXPECT_NEAR(glm::dot(glm::normalize(plane.normal), glm::dvec3(1, 0, 0)), 1.0, 1e-9);
    EXPECT_NEAR(plane.point.x, 0.25, 1e-9);
    CutResult r = PlaneCutter().cut(cube, plane);
    ASSERT_EQ(checks::checkCut(cube, plane, r), "");
    ASSERT_EQ(r.pieces.size(), 2u);
    EXPECT_NEAR(r.pieces[0].volume, 0.25, 1e-6);
}

TEST(PlaneCutter, UvSeamsArePreservedAndInterpolated) {
    geometry::Mesh character = corpus::characterLike(40, 21);
    ASSERT_GT(character.vertexCount(), character.topology().pointCount()); // it has seams
    CutPlane plane{{0, 0.1, 0}, {0.2, 1, 0.1}};
    CutOptions options;
    options.capUvRegion = {{0.9f, 0.0f}, {1.0f, 0.05f}};
    CutResult r = PlaneCutter().cut(character, plane, options);
    ASSERT_EQ(checks::checkCut(character, plane, r, options), "");
    for (const CutPiece& p : r.pieces) {
        const geometry::Mesh& m = p.mesh;
        EXPECT_GT(m.vertexCount(), m.topology().pointCount()); // seams still split vertices...
        EXPECT_TRUE(m.topology().isClosed());                  // ...but not the topology
        ASSERT_EQ(m.tangents.size(), m.vertexCount());
        // Non-cap vertices keep UVs inside the character's atlas; cap vertices use the region.
        for (std::size_t t = 0; t < m.triangleCount() - p.capTriangleCount; ++t)
            for (int k = 0; k < 3; ++k) {
                glm::vec2 uv = m.uv0[m.indices[3 * t + k]];
                EXPECT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1);
            }
    }
    // The cap keeps its aspect ratio: it spans the region's full height (the narrower side) or
    // width.
    glm::vec2 lo(1e9f), hi(-1e9f);
    const CutPiece& top = r.pieces[0];
    for (std::size_t t = top.mesh.triangleCount() - top.capTriangleCount;
         t < top.mesh.triangleCount(); ++t)
        for (int k = 0; k < 3; ++k) {
            lo = glm::min(lo, top.mesh.uv0[top.mesh.indices[3 * t + k]]);
            hi = glm::max(hi, top.mesh.uv0[top.mesh.indices[3 * t + k]]);
        }
    EXPECT_NEAR(lo.x, 0.9f, 1e-6f);
    EXPECT_NEAR(lo.y, 0.0f, 1e-6f);
    EXPECT_TRUE(std::abs(hi.x - 1.0f) < 1e-5f || std::abs(hi.y - 0.05f) < 1e-5f);
}

TEST(PlaneCutter, PlaneAlongAConcaveEdgeIsMovedOffIt) {
    // An L-shaped prism; the plane x + y = 2 contains its concave edge, whose two faces are
    // both above: cut exactly, the two arm tips would touch along that edge only.
    const glm::vec2 outline[6] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
    geometry::Mesh l;
    l.submeshes.push_back({});
    for (float z : {0.0f, 1.0f})
        for (glm::vec2 p : outline)
            l.positions.push_back({p.x, p.y, z});
    const std::uint32_t top = 6;
    for (std::uint32_t i = 0; i < 6; ++i) {
        std::uint32_t j = (i + 1) % 6;
        l.addTriangle(i, j, top + j);
        l.addTriangle(i, top + j, top + i);
    }
    for (std::uint32_t k = 1; k < 5; ++k) {
        l.addTriangle(top, top + k, top + k + 1);
        l.addTriangle(0, k + 1, k);
    }
    ASSERT_TRUE(l.topology().isClosed());
    ASSERT_NEAR(geometry::signedVolume(l), 3.0, 1e-9);
    CutPlane plane{{1, 1, 0}, {1, 1, 0}};
    CutResult r = PlaneCutter().cut(l, plane);
    ASSERT_EQ(checks::checkCut(l, plane, r), "");
    ASSERT_EQ(r.pieces.size(), 3u);
    EXPECT_EQ(countSide(r, CutSide::Above), 2u);
    // Moved by a few tolerances (~1e-5 here): the volumes shift by that times the cap's area.
    EXPECT_NEAR(r.pieces[0].volume, 0.5, 1e-4);
    EXPECT_NEAR(r.pieces[1].volume, 0.5, 1e-4);
    EXPECT_NEAR(r.pieces[2].volume, 2.0, 1e-4);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.back().find("concave edge"), std::string::npos);
}
