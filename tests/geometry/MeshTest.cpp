#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

using namespace kage::geometry;

TEST(Mesh, ValidateFindsBrokenLayouts) {
    Mesh m = makeBox();
    EXPECT_EQ(m.validate(), "");
    Mesh badIndex = m;
    badIndex.indices[5] = 1000;
    EXPECT_NE(badIndex.validate().find("out of range"), std::string::npos);
    Mesh badUv = m;
    badUv.uv0.pop_back();
    EXPECT_NE(badUv.validate().find("uv0"), std::string::npos);
    Mesh badSubmesh = m;
    badSubmesh.triangleSubmesh[3] = 7;
    EXPECT_NE(badSubmesh.validate().find("submesh"), std::string::npos);
    Mesh badCount = m;
    badCount.triangleSubmesh.pop_back();
    EXPECT_NE(badCount.validate().find("triangleSubmesh"), std::string::npos);
}

TEST(Mesh, AppendMergesSubmeshesAndOffsetsIndices) {
    Mesh a = makeBox({1, 1, 1}, 1, {.material = "wood"});
    Mesh b = makeBox({1, 1, 1}, 1, {.material = "metal"});
    b.uv1.assign(b.vertexCount(), glm::vec2(0.5f));
    for (glm::vec3& p : b.positions)
        p.x += 5;
    Mesh c = a;
    c.append(b);
    c.append(a);
    EXPECT_EQ(c.validate(), "");
    EXPECT_EQ(c.triangleCount(), 36u);
    ASSERT_EQ(c.submeshes.size(), 2u);
    EXPECT_EQ(c.triangleSubmesh[0], 0u);
    EXPECT_EQ(c.triangleSubmesh[12], 1u);
    EXPECT_EQ(c.triangleSubmesh[24], 0u);
    EXPECT_EQ(c.indices[36], a.indices[0] + a.vertexCount());
    EXPECT_EQ(c.uv1.size(), c.vertexCount());
    // The two copies of `a` coincide and share every edge (non-manifold); `b` stands apart.
    EXPECT_EQ(c.topology().componentCount(), 2u);
    EXPECT_EQ(c.topology().nonManifoldEdges().size(), 18u);
}

TEST(Mesh, SortBySubmeshMakesDrawRanges) {
    Mesh m = makeBox();
    m.submeshes.push_back({"top", "paint"});
    for (std::size_t t = 0; t < m.triangleCount(); t += 2)
        m.triangleSubmesh[t] = 1;
    glm::uvec3 firstOdd = m.triangle(1);
    auto ranges = m.sortTrianglesBySubmesh();
    ASSERT_EQ(ranges.size(), 2u);
    EXPECT_EQ(ranges[0].submesh, 0u);
    EXPECT_EQ(ranges[0].indexCount, 18u);
    EXPECT_EQ(ranges[1].firstIndex, 18u);
    EXPECT_EQ(m.triangle(0), firstOdd); // stable
    EXPECT_EQ(m.validate(), "");
    EXPECT_TRUE(m.topology().isClosed());
}

TEST(Mesh, RemoveUnusedVerticesCompactsAttributes) {
    Mesh m = makeBox();
    m.indices.resize(6); // keep the first face only
    m.triangleSubmesh.resize(2);
    EXPECT_EQ(m.removeUnusedVertices(), 20u);
    EXPECT_EQ(m.vertexCount(), 4u);
    EXPECT_EQ(m.uv0.size(), 4u);
    EXPECT_EQ(m.validate(), "");
}

TEST(Mesh, ComputeNormalsPointOutward) {
    Mesh m = makeSphere(1.0f, 16, 8, {.uvSeams = false});
    m.normals.clear();
    m.computeNormals();
    for (std::size_t v = 0; v < m.vertexCount(); ++v)
        EXPECT_GT(glm::dot(m.normals[v], glm::normalize(m.positions[v])), 0.9f);
}
