#include "runtime/geometry/Topology.h"
#include "runtime/geometry/Mesh.h"

#include <gtest/gtest.h>

using namespace kage::geometry;

namespace {

Mesh meshOf(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
    Mesh m;
    m.positions = std::move(positions);
    m.submeshes.push_back({});
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
        m.addTriangle(indices[i], indices[i + 1], indices[i + 2]);
    return m;
}

Mesh tetrahedron() {
    return meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                  {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
}

} // namespace

TEST(Topology, SingleTriangleIsOpenWithThreeBoundaryEdges) {
    Topology t = Topology::build(meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}));
    EXPECT_EQ(t.pointCount(), 3u);
    EXPECT_EQ(t.edgeCount(), 3u);
    EXPECT_EQ(t.boundaryEdges().size(), 3u);
    EXPECT_EQ(t.boundaryLoopCount(), 1u);
    EXPECT_FALSE(t.isClosed());
    EXPECT_TRUE(t.isManifold());
    EXPECT_EQ(t.eulerCharacteristic(), 1);
}

TEST(Topology, TetrahedronIsClosedManifoldSphere) {
    Topology t = Topology::build(tetrahedron());
    EXPECT_EQ(t.edgeCount(), 6u);
    EXPECT_TRUE(t.boundaryEdges().empty());
    EXPECT_TRUE(t.isClosed());
    EXPECT_TRUE(t.isManifold());
    EXPECT_TRUE(t.isConsistentlyOriented());
    EXPECT_EQ(t.eulerCharacteristic(), 2);
    EXPECT_EQ(t.componentCount(), 1u);
    for (std::uint32_t e = 0; e < t.edgeCount(); ++e)
        EXPECT_EQ(t.edgeTriangleCount(e), 2u);
}

TEST(Topology, SeamDuplicatesWeldIntoOnePoint) {
    // Two triangles sharing the edge (1,0,0)-(0,1,0), but each with its own copies (a UV seam).
    Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                    {0, 1, 2, 3, 4, 5});
    m.uv0 = {{0, 0}, {1, 0}, {0, 1}, {0.5f, 0.5f}, {1, 1}, {0.2f, 0.7f}};
    Topology t = Topology::build(m);
    EXPECT_EQ(t.pointCount(), 4u);
    EXPECT_EQ(t.pointOfVertex(1), t.pointOfVertex(3));
    EXPECT_EQ(t.pointOfVertex(2), t.pointOfVertex(5));
    EXPECT_EQ(t.edgeCount(), 5u);
    EXPECT_EQ(t.boundaryEdges().size(), 4u);
    std::uint32_t shared = t.findEdge(t.pointOfVertex(1), t.pointOfVertex(2));
    ASSERT_NE(shared, Topology::kNone);
    EXPECT_EQ(t.edgeTriangleCount(shared), 2u);
    EXPECT_EQ(t.oppositeTriangle(shared, 0), 1u);
    EXPECT_EQ(t.oppositeTriangle(shared, 1), 0u);
    EXPECT_EQ(t.triangleEdge(0, 1), shared);
    EXPECT_TRUE(t.isConsistentlyOriented());
}

TEST(Topology, NegativeZeroWeldsWithPositiveZero) {
    Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0f, 0, 0}}, {0, 1, 2, 3, 2, 1});
    EXPECT_EQ(Topology::build(m).pointCount(), 3u);
}

TEST(Topology, ThreeTrianglesOnOneEdgeAreNonManifold) {
    Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                    {0, 1, 2, 1, 0, 3, 0, 1, 4});
    Topology t = Topology::build(m);
    ASSERT_EQ(t.nonManifoldEdges().size(), 1u);
    const Topology::Edge& e = t.edge(t.nonManifoldEdges()[0]);
    EXPECT_EQ(t.pointPosition(e.a), glm::vec3(0, 0, 0));
    EXPECT_EQ(t.pointPosition(e.b), glm::vec3(1, 0, 0));
    EXPECT_EQ(t.edgeTriangleCount(t.nonManifoldEdges()[0]), 3u);
    EXPECT_FALSE(t.isManifold());
    EXPECT_FALSE(t.isClosed());
}

TEST(Topology, BowtieVertexIsNonManifoldPoint) {
    Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {0, 1, 2, 0, 3, 4});
    Topology t = Topology::build(m);
    EXPECT_TRUE(t.nonManifoldEdges().empty());
    ASSERT_EQ(t.nonManifoldPoints().size(), 1u);
    EXPECT_EQ(t.pointPosition(t.nonManifoldPoints()[0]), glm::vec3(0, 0, 0));
    EXPECT_FALSE(t.isManifold());
    EXPECT_EQ(t.componentCount(), 2u);
}

TEST(Topology, FlippedTriangleIsReportedInconsistent) {
    Mesh m = tetrahedron();
    std::swap(m.indices[1], m.indices[2]);
    Topology t = Topology::build(m);
    EXPECT_TRUE(t.isClosed());
    EXPECT_FALSE(t.isConsistentlyOriented());
    EXPECT_EQ(t.inconsistentEdges().size(), 3u);
}

TEST(Topology, DegenerateAndOutOfRangeTrianglesAddNoEdges) {
    Mesh m = tetrahedron();
    m.positions.push_back({0, 0, 0}); // a copy of vertex 0
    m.addTriangle(0, 4, 1);           // welds to two points
    m.indices.insert(m.indices.end(), {0, 1, 99});
    m.triangleSubmesh.push_back(0);
    Topology t = Topology::build(m);
    EXPECT_EQ(t.degenerateTriangles(), (std::vector<std::uint32_t>{4, 5}));
    EXPECT_EQ(t.edgeCount(), 6u);
    EXPECT_TRUE(t.isClosed());
    EXPECT_EQ(t.triangleEdge(4, 0), Topology::kNone);
    EXPECT_EQ(t.eulerCharacteristic(), 2);
}

TEST(Topology, MeshCachesUntilEdited) {
    Mesh m = tetrahedron();
    const Topology* first = &m.topology();
    EXPECT_EQ(&m.topology(), first);
    Mesh copy = m;
    EXPECT_EQ(&copy.topology(), first); // copies share the index
    copy.indices.resize(9);
    copy.triangleSubmesh.resize(3);
    EXPECT_FALSE(copy.topology().isClosed());
    EXPECT_EQ(copy.topology().boundaryEdges().size(), 3u);
    EXPECT_TRUE(m.topology().isClosed());
    m.positions[3] = {0, 0, 2};
    EXPECT_NE(geometryFingerprint(m), geometryFingerprint(tetrahedron()));
    EXPECT_EQ(m.topology().pointPosition(3), glm::vec3(0, 0, 2));
}

TEST(Topology, VolumeSumsGiveTheSolidsVolumeAndCentroid) {
    Mesh m = tetrahedron();
    for (glm::vec3& p : m.positions)
        p += glm::vec3(100.0f, -40.0f, 7.0f); // far from the origin
    const Topology topology = Topology::build(m);
    const Topology::VolumeSums& sums = topology.volumeSums();
    EXPECT_NEAR(sums.volume6, 1.0, 1e-9); // the unit corner tetrahedron: volume 1/6
    const glm::dvec3 centroid = sums.reference + sums.moment / (4.0 * sums.volume6);
    EXPECT_NEAR(centroid.x, 100.25, 1e-9);
    EXPECT_NEAR(centroid.y, -39.75, 1e-9);
    EXPECT_NEAR(centroid.z, 7.25, 1e-9);
    EXPECT_EQ(sums.reference, glm::dvec3(100.5, -39.5, 7.5)); // the centre of the bounds
}

TEST(Topology, EveryVertexUsedCountsNonDegenerateTrianglesOnly) {
    EXPECT_TRUE(Topology::build(tetrahedron()).everyVertexUsed());
    Mesh spare = tetrahedron();
    spare.positions.push_back({5, 5, 5}); // no triangle uses it
    EXPECT_FALSE(Topology::build(spare).everyVertexUsed());
    Mesh degenerate = tetrahedron();
    degenerate.positions.push_back({0, 0, 0}); // a copy of vertex 0, used by a degenerate triangle
    degenerate.addTriangle(0, 4, 1);
    EXPECT_FALSE(Topology::build(degenerate).everyVertexUsed());
}
