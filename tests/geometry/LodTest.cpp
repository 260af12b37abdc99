#include "runtime/geometry/Lod.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace kage;
using namespace kage::geometry;

namespace {

void expectClosedLevel(const LodLevel& level, std::size_t target) {
    EXPECT_EQ(level.mesh.validate(), "");
    EXPECT_EQ(level.mesh.triangleCount(), target);
    const Topology& t = level.mesh.topology();
    EXPECT_TRUE(t.isClosed());
    EXPECT_TRUE(t.isManifold());
    EXPECT_TRUE(t.isConsistentlyOriented());
}

} // namespace

TEST(Lod, TorusLevelsAreClosedAndHitTheirTargets) {
    Mesh torus = makeTorus(1.0f, 0.3f, 64, 32);
    float previous = 0.0f;
    for (float ratio : {0.5f, 0.25f, 0.1f}) {
        LodLevel level = generateLod(torus, {.ratio = ratio, .progress = {}});
        std::size_t target = static_cast<std::size_t>(std::llround(torus.triangleCount() * ratio));
        // A closed triangle mesh loses faces in pairs: the target is met to within one.
        EXPECT_LE(level.mesh.triangleCount(), target + 1);
        EXPECT_GE(level.mesh.triangleCount() + 1, target);
        expectClosedLevel(level, level.mesh.triangleCount());
        EXPECT_EQ(level.mesh.topology().eulerCharacteristic(), 0); // still a torus
        EXPECT_GT(level.geometricError, previous);                 // coarser levels stray further
        EXPECT_LT(level.geometricError, 0.3f);
        previous = level.geometricError;
    }
}

TEST(Lod, TriangleCountTargetOnSphere) {
    Mesh sphere = makeSphere(1.0f, 48, 24, {.uvSeams = false});
    LodLevel level = generateLod(sphere, {.targetTriangles = 500, .progress = {}});
    expectClosedLevel(level, 500);
    EXPECT_EQ(level.mesh.topology().eulerCharacteristic(), 2);
    EXPECT_NEAR(signedVolume(level.mesh), signedVolume(sphere), 0.15 * signedVolume(sphere));
    EXPECT_GT(level.relativeError, 0.0f);
}

TEST(Lod, SeamsKeepTheirUvs) {
    Mesh torus = makeTorus(1.0f, 0.3f, 48, 24);
    LodLevel level = generateLod(torus, {.ratio = 0.3f, .progress = {}});
    EXPECT_TRUE(level.mesh.topology().isClosed());
    // Every remaining vertex carries exactly the UV and position of a source vertex.
    for (std::size_t v = 0; v < level.mesh.vertexCount(); ++v) {
        bool found = false;
        for (std::size_t s = 0; s < torus.vertexCount() && !found; ++s)
            found =
                torus.positions[s] == level.mesh.positions[v] && torus.uv0[s] == level.mesh.uv0[v];
        ASSERT_TRUE(found) << "vertex " << v;
    }
    // The seam (u = 0 / u = 1) survives: some vertices still sit at u = 1.
    EXPECT_TRUE(std::any_of(level.mesh.uv0.begin(), level.mesh.uv0.end(),
                            [](const glm::vec2& uv) { return uv.x == 1.0f; }));
    // No triangle straddles the seam (UVs spanning more than half the texture).
    for (std::size_t t = 0; t < level.mesh.triangleCount(); ++t) {
        glm::uvec3 f = level.mesh.triangle(t);
        float lo = std::min({level.mesh.uv0[f.x].x, level.mesh.uv0[f.y].x, level.mesh.uv0[f.z].x});
        float hi = std::max({level.mesh.uv0[f.x].x, level.mesh.uv0[f.y].x, level.mesh.uv0[f.z].x});
        EXPECT_LT(hi - lo, 0.5f) << "triangle " << t;
    }
}

TEST(Lod, OpenMeshKeepsItsBoundary) {
    Mesh box = makeBox({1, 1, 1}, 8, {.uvSeams = false});
    // Remove the top face's triangles to open it.
    Mesh open;
    open.positions = box.positions;
    open.normals = box.normals;
    open.submeshes = box.submeshes;
    for (std::size_t t = 0; t < box.triangleCount(); ++t) {
        glm::uvec3 f = box.triangle(t);
        if (box.positions[f.x].y == 0.5f && box.positions[f.y].y == 0.5f &&
            box.positions[f.z].y == 0.5f)
            continue;
        open.addTriangle(f.x, f.y, f.z, box.triangleSubmesh[t]);
    }
    open.removeUnusedVertices();
    const std::size_t boundary = open.topology().boundaryEdges().size();
    LodLevel level = generateLod(open, {.ratio = 0.3f, .progress = {}});
    EXPECT_EQ(level.mesh.topology().boundaryEdges().size(), boundary);
    EXPECT_EQ(level.mesh.topology().boundaryLoopCount(), 1u);
    EXPECT_LT(level.mesh.triangleCount(), open.triangleCount());
}

TEST(Lod, HausdorffAndSwitchDistance) {
    Mesh a = makeBox({2, 2, 2}, 1, {.uvSeams = false});
    Mesh b = a;
    for (glm::vec3& p : b.positions)
        p *= 1.5f; // box of half size 1.5 vs 1
    EXPECT_NEAR(hausdorffDistance(a, b), std::sqrt(3.0f) * 0.5f, 1e-5f);
    EXPECT_LT(hausdorffDistance(a, a), 1e-6f);
    EXPECT_NEAR(lodSwitchDistance(0.01f, 1.0f, 1.0f, 1000.0f),
                0.01f * 1000.0f / (2 * std::tan(0.5f)), 1e-4f);
    // Ratio 1 or an empty mesh: nothing to do, nothing broken.
    EXPECT_EQ(generateLod(a, {.ratio = 1.0f, .progress = {}}).mesh.triangleCount(), 12u);
    EXPECT_EQ(generateLod(Mesh{}, {.ratio = 0.5f, .progress = {}}).mesh.triangleCount(), 0u);
}

TEST(Lod, HardEdgesAloneDoNotBlockCollapses) {
    // Faceted export: every face has its own normal, so every position has several corners.
    Mesh faceted;
    Mesh sphere = makeSphere(1.0f, 32, 16, {.uvSeams = false});
    faceted.submeshes = sphere.submeshes;
    for (std::size_t t = 0; t < sphere.triangleCount(); ++t) {
        glm::uvec3 f = sphere.triangle(t);
        glm::vec3 a = sphere.positions[f.x], b = sphere.positions[f.y], c = sphere.positions[f.z];
        glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        std::uint32_t base = static_cast<std::uint32_t>(faceted.positions.size());
        faceted.positions.insert(faceted.positions.end(), {a, b, c});
        faceted.normals.insert(faceted.normals.end(), {n, n, n});
        faceted.addTriangle(base, base + 1, base + 2);
    }
    ASSERT_TRUE(faceted.topology().isClosed());
    LodLevel level = generateLod(faceted, {.ratio = 0.25f, .progress = {}});
    expectClosedLevel(level, faceted.triangleCount() / 4);
}

TEST(Lod, ProgressRisesToOneAndMatchesTheLevelWithoutIt) {
    Mesh sphere = makeSphere(1.0f, 96, 48);
    std::vector<float> reported;
    LodOptions options{.ratio = 0.2f, .progress = {}};
    LodLevel plain = generateLod(sphere, options);
    options.progress = [&](float fraction) {
        reported.push_back(fraction);
        return true;
    };
    LodLevel level = generateLod(sphere, options);
    EXPECT_FALSE(level.cancelled);
    ASSERT_GT(reported.size(), 5u); // reported during the decimation, not only at its ends
    EXPECT_EQ(reported.front(), 0.0f);
    EXPECT_EQ(reported.back(), 1.0f);
    EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
    bool midway =
        std::any_of(reported.begin(), reported.end(), [](float f) { return f > 0.1f && f < 0.7f; });
    EXPECT_TRUE(midway);
    EXPECT_EQ(level.mesh.triangleCount(), plain.mesh.triangleCount());
    EXPECT_EQ(level.mesh.positions, plain.mesh.positions);
    EXPECT_FLOAT_EQ(level.geometricError, plain.geometricError);
}

TEST(Lod, ProgressCallbackCancelsPartWayThroughOneLevel) {
    Mesh sphere = makeSphere(1.0f, 160, 80);
    for (float stopAt : {0.3f, 0.9f}) { // inside the decimation, inside the error estimate
        int callsAfterCancel = 0;
        bool cancelled = false;
        float last = 0.0f;
        LodLevel level = generateLod(sphere, {.ratio = 0.1f, .progress = [&](float fraction) {
                                                  if (cancelled) ++callsAfterCancel;
                                                  last = fraction;
                                                  cancelled = cancelled || fraction >= stopAt;
                                                  return !cancelled;
                                              }});
        EXPECT_TRUE(level.cancelled) << stopAt;
        EXPECT_TRUE(level.mesh.empty()) << stopAt;
        EXPECT_EQ(callsAfterCancel, 0) << stopAt; // nothing more once it said stop
        EXPECT_LT(last, 1.0f) << stopAt;          // it never got to the end
    }
}
