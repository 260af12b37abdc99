#include "runtime/geometry/MeshReport.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

using namespace kage;
using namespace kage::geometry;

TEST(MeshReport, ClosedMeshHasVolumeAndNoLocations) {
    MeshReport r = reportMesh(makeBox({2, 1, 1}, 1, {.material = "Stone"}));
    EXPECT_EQ(r.triangles, 12u);
    EXPECT_EQ(r.vertices, 24u);
    EXPECT_EQ(r.points, 8u);
    EXPECT_TRUE(r.closed);
    ASSERT_TRUE(r.volume);
    EXPECT_DOUBLE_EQ(*r.volume, 2.0);
    std::string json = r.toJson("box.obj");
    EXPECT_EQ(json.front(), '{');
    EXPECT_EQ(json.back(), '}');
    EXPECT_NE(json.find("\"file\":\"box.obj\""), std::string::npos);
    EXPECT_NE(
        json.find("\"submeshes\":[{\"name\":\"box\",\"material\":\"Stone\",\"triangles\":12}]"),
        std::string::npos);
    EXPECT_NE(json.find("\"bounds\":{\"min\":[-1,-0.5,-0.5],\"max\":[1,0.5,0.5],\"size\":[2,1,1]}"),
              std::string::npos);
    EXPECT_NE(json.find("\"closed\":true,\"manifold\":true"), std::string::npos);
    EXPECT_NE(json.find("\"volume\":2,"), std::string::npos);
    EXPECT_NE(r.toText().find("closed: yes"), std::string::npos);
}

TEST(MeshReport, OpenAndNonManifoldMeshesSayWhere) {
    core::Diagnostics d;
    auto m = importMesh(test::referenceMeshes() / "nonmanifold.obj", d);
    ASSERT_TRUE(m);
    MeshReport r = reportMesh(*m);
    EXPECT_FALSE(r.closed);
    EXPECT_FALSE(r.volume);
    EXPECT_EQ(r.boundaryEdges, 9u);
    ASSERT_EQ(r.nonManifoldEdgeLocations.size(), 1u);
    EXPECT_EQ(r.nonManifoldEdgeLocations[0].b, glm::vec3(1, 1, 0));
    std::string json = r.toJson();
    EXPECT_NE(json.find("\"volume\":null"), std::string::npos);
    EXPECT_NE(json.find("\"nonManifoldEdges\":[[[0,0,0],[1,1,0]]]"), std::string::npos);
    EXPECT_NE(r.toText().find("non-manifold edge 0 0 0 - 1 1 0"), std::string::npos);
}

TEST(MeshReport, FromBytesWithoutAFile) {
    core::Diagnostics d;
    auto model = importModelFromBytes("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", MeshFormat::Off,
                                      "mem.off", d);
    ASSERT_TRUE(model) << d.toString();
    EXPECT_EQ(reportMesh(model->flatten()).boundaryLoops, 1u);
    EXPECT_FALSE(importModelFromBytes("junk", MeshFormat::Unknown, "mem", d));
    EXPECT_TRUE(d.hasErrors());
}
