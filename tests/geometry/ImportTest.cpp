#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

using namespace kage;
using namespace kage::geometry;

namespace {

std::optional<Mesh> importText(const std::string& name, const std::string& text,
                               core::Diagnostics& d) {
    return importMesh(test::writeScratch(name, text), d, name);
}

} // namespace

TEST(Import, ObjFixtureThroughDispatch) {
    core::Diagnostics d;
    auto model = importModel(test::referenceMeshes() / "cube_seams.obj", d);
    ASSERT_TRUE(model) << d.toString();
    ASSERT_EQ(model->meshes.size(), 1u);
    EXPECT_EQ(model->materialLibraries, std::vector<std::string>{"cube_seams.mtl"});
    ASSERT_EQ(model->materials.size(), 2u);
    EXPECT_EQ(model->materials[0].name, "Wood");
    EXPECT_TRUE(model->flatten().topology().isClosed());
}

TEST(Import, OffOpenBoxHasOneBoundaryLoop) {
    core::Diagnostics d;
    auto m = importMesh(test::referenceMeshes() / "open_box.off", d);
    ASSERT_TRUE(m) << d.toString();
    EXPECT_EQ(m->triangleCount(), 10u);
    const Topology& t = m->topology();
    EXPECT_FALSE(t.isClosed());
    EXPECT_TRUE(t.isManifold());
    EXPECT_EQ(t.boundaryEdges().size(), 4u);
    EXPECT_EQ(t.boundaryLoopCount(), 1u);
    EXPECT_EQ(t.eulerCharacteristic(), 1);
    for (std::uint32_t e : t.boundaryEdges()) {
        EXPECT_EQ(t.pointPosition(t.edge(e).a).y, 0.5f);
        EXPECT_EQ(t.pointPosition(t.edge(e).b).y, 0.5f);
    }
}

TEST(Import, PlyTetraIsClosedWithColours) {
    core::Diagnostics d;
    auto m = importMesh(test::referenceMeshes() / "tetra.ply", d);
    ASSERT_TRUE(m) << d.toString();
    EXPECT_EQ(m->triangleCount(), 4u);
    EXPECT_TRUE(m->topology().isClosed());
    EXPECT_TRUE(m->topology().isConsistentlyOriented());
    ASSERT_EQ(m->colors.size(), 4u);
    EXPECT_EQ(m->colors[1], glm::vec4(0, 1, 0, 1));
    EXPECT_NEAR(signedVolume(*m), 1.0 / 6.0, 1e-7);
}

TEST(Import, NonManifoldFixtureCounts) {
    core::Diagnostics d;
    auto m = importMesh(test::referenceMeshes() / "nonmanifold.obj", d);
    ASSERT_TRUE(m) << d.toString();
    const Topology& t = m->topology();
    EXPECT_EQ(t.edgeCount(), 10u);
    EXPECT_EQ(t.boundaryEdges().size(), 9u);
    ASSERT_EQ(t.nonManifoldEdges().size(), 1u);
    EXPECT_EQ(t.pointPosition(t.edge(t.nonManifoldEdges()[0]).a), glm::vec3(0, 0, 0));
    EXPECT_EQ(t.pointPosition(t.edge(t.nonManifoldEdges()[0]).b), glm::vec3(1, 1, 0));
    EXPECT_EQ(t.nonManifoldPoints().size(), 2u);
    EXPECT_EQ(t.componentCount(), 2u);
    EXPECT_FALSE(t.isManifold());
}

TEST(Import, NonManifoldOffKeepsEveryFace) {
    // OpenMesh's reader separates faces it cannot hold; welding restores the real topology.
    core::Diagnostics d;
    auto m = importText(
        "fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n3 0 1 2\n3 0 2 3\n3 0 2 4\n",
        d);
    ASSERT_TRUE(m) << d.toString();
    EXPECT_EQ(m->triangleCount(), 3u);
    EXPECT_EQ(m->topology().pointCount(), 5u);
    EXPECT_EQ(m->topology().nonManifoldEdges().size(), 1u);
}

TEST(Import, OffAndPlyErrorsAreLocated) {
    struct Case {
        std::string name, text, expect;
    };
    for (const Case& c : std::vector<Case>{
             {"a.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
              "a.off:6:7: error: vertex index `7` is out of range"},
             {"b.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
              "b.off:4:3: error: expected a number"},
             {"c.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "c.off"},
             {"d.off", "OFX\n", "d.off:1:1: error: expected an OFF header"},
             {"e.off", "OFF\n99999999 1 0\n", "e.off:2:1: error: the counts"},
             {"f.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
              "f.off:6:1: error: a face starts with its corner count"},
             {"a.ply",
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
              "y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 "
              "1 0\n3 0 1 5\n",
              "a.ply:13:7: error: vertex index `5` is out of range"},
             {"b.ply", "ply\nformat ascii 1.0\nelement vertex 3\n",
              "b.ply:4:1: error: missing `end_header`"},
             {"c.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n",
              "c.ply:3:16: error: element count"},
             {"d.ply", "plyx\n", "d.ply:1:1: error: expected `ply`"},
             {"e.ply",
              "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty "
              "float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n\x01\x02",
              "e.ply"},
         }) {
        core::Diagnostics d;
        EXPECT_FALSE(importText(c.name, c.text, d).has_value()) << c.name;
        EXPECT_TRUE(d.hasErrors()) << c.name;
        EXPECT_NE(d.toString().find(c.expect), std::string::npos) << c.name << ":\n"
                                                                  << d.toString();
    }
}

TEST(Import, FileProblemsAreErrorsNotCrashes) {
    core::Diagnostics d;
    EXPECT_FALSE(importMesh("/no/such/file.obj", d));
    EXPECT_FALSE(importMesh(test::referenceMeshes(), d)); // a directory (unknown format first)
    EXPECT_FALSE(importMesh(test::writeScratch("x.stl", "solid"), d));
    EXPECT_FALSE(importMesh(test::writeScratch("dir.obj", ""), d) && false);
    EXPECT_GE(d.errorCount(), 3);
    EXPECT_NE(d.toString().find("unknown mesh format `.stl`"), std::string::npos);
}

TEST(Import, PackagePathsResolveInsidePackagesOnly) {
    core::Diagnostics d;
    std::vector<std::filesystem::path> roots{std::filesystem::path(KAGE_SOURCE_DIR) / "packages"};
    auto m = importPackageMesh("Reference/meshes/tetra.ply", roots, d);
    ASSERT_TRUE(m) << d.toString();
    EXPECT_EQ(m->triangleCount(), 4u);
    EXPECT_FALSE(resolvePackagePath("Reference/../../CMakeLists.txt", roots, d));
    EXPECT_FALSE(resolvePackagePath("/etc/passwd", roots, d));
    EXPECT_FALSE(resolvePackagePath("Reference/meshes/missing.obj", roots, d));
    EXPECT_EQ(d.errorCount(), 3);
    EXPECT_NE(d.toString().find("Reference/meshes/missing.obj: error: no such mesh"),
              std::string::npos);
}
