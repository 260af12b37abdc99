#include "runtime/geometry/Primitives.h"
#include "runtime/geometry/Topology.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace kage::geometry;

namespace {

void expectClosedManifold(const Mesh& m, long long euler) {
    EXPECT_EQ(m.validate(), "");
    const Topology& t = m.topology();
    EXPECT_TRUE(t.isClosed());
    EXPECT_TRUE(t.isManifold());
    EXPECT_TRUE(t.isConsistentlyOriented());
    EXPECT_TRUE(t.degenerateTriangles().empty());
    EXPECT_EQ(t.componentCount(), 1u);
    EXPECT_EQ(t.eulerCharacteristic(), euler);
}

class PrimitiveVariants : public ::testing::TestWithParam<bool> {};

} // namespace

TEST_P(PrimitiveVariants, BoxIsClosedWithExactVolume) {
    const PrimitiveOptions options{.uvSeams = GetParam()};
    Mesh m = makeBox({2, 1, 3}, 3, options);
    EXPECT_EQ(m.triangleCount(), 6u * 9 * 2);
    expectClosedManifold(m, 2);
    EXPECT_NEAR(signedVolume(m), 6.0, 1e-9);
    EXPECT_NEAR(surfaceArea(m), 2 * (2 + 6 + 3), 1e-9);
    EXPECT_EQ(m.topology().pointCount(), 8u + 12u * 2 + 6u * 4);
    if (GetParam()) {
        EXPECT_EQ(m.vertexCount(), 6u * 16);
        EXPECT_EQ(m.uv0.size(), m.vertexCount());
        EXPECT_EQ(m.tangents.size(), m.vertexCount());
    } else {
        EXPECT_EQ(m.vertexCount(), m.topology().pointCount());
        EXPECT_TRUE(m.uv0.empty());
    }
}

TEST_P(PrimitiveVariants, SphereIsClosedAndNearItsVolume) {
    Mesh m = makeSphere(1.0f, 64, 32, {.uvSeams = GetParam()});
    expectClosedManifold(m, 2);
    EXPECT_EQ(m.triangleCount(), 2u * 64 * 30 + 2u * 64);
    EXPECT_NEAR(signedVolume(m), 4.0 / 3.0 * std::numbers::pi, 0.02);
    EXPECT_EQ(m.topology().pointCount(), 64u * 31 + 2);
    if (GetParam()) {
        EXPECT_EQ(m.vertexCount(), 65u * 33 - 2); // each pole row has 64 corners, one per segment
    }
}

TEST_P(PrimitiveVariants, TorusIsClosedGenusOne) {
    Mesh m = makeTorus(1.0f, 0.25f, 48, 24, {.uvSeams = GetParam()});
    expectClosedManifold(m, 0);
    EXPECT_EQ(m.triangleCount(), 2u * 48 * 24);
    EXPECT_EQ(m.topology().pointCount(), 48u * 24);
    EXPECT_EQ(m.vertexCount(), GetParam() ? 49u * 25 : 48u * 24);
    EXPECT_NEAR(signedVolume(m), 2 * std::numbers::pi * std::numbers::pi * 1.0 * 0.25 * 0.25, 0.02);
}

TEST_P(PrimitiveVariants, TubeIsClosedGenusOne) {
    Mesh m = makeTube(0.5f, 0.3f, 2.0f, 40, 3, {.uvSeams = GetParam()});
    expectClosedManifold(m, 0);
    EXPECT_EQ(m.triangleCount(), 2u * 40 * 3 * 2 + 2u * 40 * 2);
    EXPECT_NEAR(signedVolume(m), std::numbers::pi * (0.25 - 0.09) * 2.0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Seams, PrimitiveVariants, ::testing::Values(true, false));

TEST(Primitives, SeamVariantHasUnitNormalsAndTangents) {
    Mesh m = makeTorus(1.0f, 0.3f, 16, 8);
    ASSERT_EQ(m.normals.size(), m.vertexCount());
    for (std::size_t v = 0; v < m.vertexCount(); ++v) {
        EXPECT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(glm::vec3(m.tangents[v])), 1.0f, 1e-4f);
        EXPECT_NEAR(glm::dot(glm::vec3(m.tangents[v]), m.normals[v]), 0.0f, 1e-4f);
    }
    EXPECT_EQ(m.submeshes.size(), 1u);
    EXPECT_EQ(m.submeshes[0].name, "torus");
}

TEST(Primitives, WeldKeepsTopology) {
    Mesh m = makeSphere(1.0f, 12, 6);
    const std::size_t edges = m.topology().edgeCount();
    weldPositions(m);
    EXPECT_EQ(m.vertexCount(), m.topology().pointCount());
    EXPECT_EQ(m.topology().edgeCount(), edges);
    EXPECT_TRUE(m.topology().isClosed());
}
