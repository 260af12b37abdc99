#include "runtime/geometry/HalfEdge.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

using namespace kage;
using namespace kage::geometry;

namespace {

void expectIdentical(const Mesh& a, const Mesh& b) {
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.tangents, b.tangents);
    EXPECT_EQ(a.uv0, b.uv0);
    EXPECT_EQ(a.uv1, b.uv1);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(a.skinWeights, b.skinWeights);
    EXPECT_EQ(a.skinJoints, b.skinJoints);
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_EQ(a.triangleSubmesh, b.triangleSubmesh);
    EXPECT_EQ(a.submeshes, b.submeshes);
}

} // namespace

TEST(HalfEdge, RoundTripIsExactWithSeams) {
    Mesh torus = makeTorus(1.0f, 0.3f, 20, 10);
    torus.submeshes.push_back({"band", "Gold"});
    for (std::size_t t = 0; t < torus.triangleCount(); t += 5)
        torus.triangleSubmesh[t] = 1;
    torus.colors.assign(torus.vertexCount(), glm::vec4(0.25f, 0.5f, 1, 1));
    HalfEdgeMesh he = toHalfEdge(torus);
    EXPECT_EQ(he.vertexCount(), 200u); // welded points, not render vertices
    EXPECT_EQ(he.faceCount(), torus.triangleCount());
    EXPECT_EQ(he.edgeCount(), torus.topology().edgeCount());
    EXPECT_EQ(he.boundaryEdgeCount(), 0u);
    expectIdentical(fromHalfEdge(he), torus);
}

TEST(HalfEdge, NonManifoldAndDegenerateFacesComeBack) {
    core::Diagnostics d;
    auto fin = importMesh(test::referenceMeshes() / "nonmanifold.obj", d);
    ASSERT_TRUE(fin) << d.toString();
    fin->positions.push_back({0, 0, 0});
    fin->addTriangle(0, 7, 1); // degenerate once welded
    HalfEdgeMesh he = toHalfEdge(*fin);
    EXPECT_GE(he.separatedFaceCount(), 1u);
    EXPECT_EQ(he.faceCount(), 4u);
    Mesh back = fromHalfEdge(he);
    expectIdentical(back, *fin);
    EXPECT_EQ(back.topology().nonManifoldEdges().size(), 1u);
}

TEST(HalfEdge, OpenMeshSeesBoundaries) {
    core::Diagnostics d;
    auto box = importMesh(test::referenceMeshes() / "open_box.off", d);
    ASSERT_TRUE(box) << d.toString();
    HalfEdgeMesh he = toHalfEdge(*box);
    EXPECT_EQ(he.boundaryEdgeCount(), 4u);
    expectIdentical(fromHalfEdge(he), *box);
}
