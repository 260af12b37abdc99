// Meshes read exactly what they say (issue 13, item 4): a byte-order mark does not hide a line,
// a file that is not text is not read as an empty mesh, coordinates are finite, a file without
// triangles is refused, and these refusals and non-manifold edges say where they are. The inputs
// are in tests/geometry/fuzz-corpus, so the fuzzer starts from them too.
#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

using namespace kage;
using namespace kage::geometry;

namespace {

std::filesystem::path corpus(const std::string& name) {
    return std::filesystem::path(KAGE_SOURCE_DIR) / "tests/geometry/fuzz-corpus" / name;
}

/** Imports a corpus file under its own name, so messages read `name:line:col: ...`. */
std::optional<Mesh> import(const std::string& name, core::Diagnostics& d) {
    return importMesh(corpus(name), d, name);
}

/** The first error of importing a corpus file that must be refused. */
core::Diagnostic firstError(const std::string& name) {
    core::Diagnostics d;
    EXPECT_FALSE(import(name, d)) << name << " was read";
    for (const core::Diagnostic& item : d.items())
        if (item.severity == core::Severity::Error) return item;
    ADD_FAILURE() << name << ": refused without an error";
    return {};
}

} // namespace

TEST(ImportHonesty, AByteOrderMarkIsSkippedAndTheFirstLineRead) {
    // The OBJ has a fifth, unused vertex: with its first `v` lost, every index would shift by
    // one and the file still load (that is what happened).
    core::Diagnostics d;
    auto obj = import("bom_tetra.obj", d);
    ASSERT_TRUE(obj) << d.toString();
    ASSERT_EQ(obj->triangleCount(), 4u);
    EXPECT_EQ(obj->positions[obj->indices[0]], glm::vec3(0, 0, 0));
    EXPECT_EQ(obj->positions[obj->indices[1]], glm::vec3(0, 1, 0));
    EXPECT_EQ(obj->positions[obj->indices[2]], glm::vec3(1, 0, 0));
    EXPECT_TRUE(obj->topology().isClosed());
    EXPECT_NEAR(signedVolume(*obj), 1.0 / 6.0, 1e-7);

    for (const char* name : {"bom_tetra.off", "bom_tetra.ply"}) {
        core::Diagnostics other;
        auto mesh = import(name, other);
        ASSERT_TRUE(mesh) << name << "\n" << other.toString();
        EXPECT_EQ(mesh->triangleCount(), 4u) << name;
        EXPECT_NEAR(signedVolume(*mesh), 1.0 / 6.0, 1e-7) << name;
    }
}

TEST(ImportHonesty, BinaryAndUtf16FilesAreNotReadAsText) {
    struct Case {
        const char* name;
        int line, column;
    };
    for (const Case& c : {Case{"utf16_triangle.obj", 1, 1}, Case{"png_as_mesh.obj", 1, 1},
                          Case{"nul_after_text.obj", 4, 8}, Case{"utf16_tetra.off", 1, 1},
                          Case{"utf16be_tetra.ply", 1, 1}}) {
        core::Diagnostic error = firstError(c.name);
        EXPECT_EQ(error.message.rfind("not a text mesh file: ", 0), 0u)
            << c.name << ": " << error.toString();
        EXPECT_EQ(error.location.line, c.line) << c.name;
        EXPECT_EQ(error.location.column, c.column) << c.name;
    }
    // What stays readable: Latin-1 in a comment (old exporters write it; nothing reads it) and
    // a binary PLY's body.
    core::Diagnostics d;
    EXPECT_TRUE(
        importMesh(test::writeScratch("latin1.obj", "# export\xE9 par Mod\xE8le\nv 0 0 0\nv "
                                                    "1 0 0\nv 0 1 0\nf 1 2 3\n"),
                   d))
        << d.toString();
    EXPECT_TRUE(importMesh(test::referenceMeshes() / "tetra.ply", d)) << d.toString();
}

TEST(ImportHonesty, CoordinatesThatAreNotFiniteAreRefusedWhereTheyAre) {
    struct Case {
        const char* name;
        int line, column;
        const char* message;
    };
    for (const Case& c :
         {Case{"nan_vertex.off", 4, 1, "expected a finite 32-bit number, found `nan`"},
          Case{"overflow_vertex.off", 5, 3, "expected a finite 32-bit number, found `1e39`"},
          Case{"inf_normal.ply", 14, 11, "expected a finite 32-bit number, found `inf`"},
          Case{"nan_normal_binary.ply", 0, 0,
               "the mesh: vertex 1 has a normal that is not a finite number"}}) {
        core::Diagnostic error = firstError(c.name);
        EXPECT_EQ(error.message, c.message) << c.name << ": " << error.toString();
        EXPECT_EQ(error.location.line, c.line) << c.name;
        EXPECT_EQ(error.location.column, c.column) << c.name;
    }
}

TEST(ImportHonesty, AFileWithoutTrianglesIsRefusedWhereItsFacesShouldBe) {
    // The first `p` line of the point cloud, the face count of the OFF, the glTF's primitive.
    core::Diagnostic obj = firstError("points_and_lines.obj");
    EXPECT_EQ(obj.toString(), "points_and_lines.obj:5:3: error: the file has no triangles "
                              "(nothing to draw, cut or collide with)");
    core::Diagnostic off = firstError("no_faces.off");
    EXPECT_EQ(off.location.line, 3);
    EXPECT_EQ(off.location.column, 3);
    EXPECT_NE(off.message.find("no triangles"), std::string::npos) << off.toString();
    core::Diagnostic gltf = firstError("points_only.gltf");
    EXPECT_EQ(gltf.message.rfind("meshes[0].primitives[0]: the file has no triangles", 0), 0u)
        << gltf.toString();
}

TEST(ImportHonesty, NonManifoldEdgesAreReportedAtTheirFirstFace) {
    core::Diagnostics d;
    ImportedModel model;
    auto obj = importMesh(corpus("nonmanifold.obj"), d, "nonmanifold.obj", &model);
    ASSERT_TRUE(obj) << d.toString();
    ASSERT_TRUE(reportNonManifoldEdge(model, *obj, d, /*asError=*/true));
    ASSERT_EQ(d.errorCount(), 1);
    // `f 1 2 3` on line 11 is the first of the three faces on the diagonal 1-3.
    EXPECT_EQ(d.items().back().toString().rfind("nonmanifold.obj:11:1: error: this face is on a "
                                                "non-manifold edge (0 0 0) - (1 1 0) that 3 "
                                                "triangles share",
                                                0),
              0u)
        << d.toString();

    core::Diagnostics g;
    ImportedModel gltfModel;
    auto gltf = importMesh(corpus("nonmanifold_fin.gltf"), g, "fin.gltf", &gltfModel);
    ASSERT_TRUE(gltf) << g.toString();
    ASSERT_TRUE(reportNonManifoldEdge(gltfModel, *gltf, g, /*asError=*/false));
    EXPECT_EQ(g.items().back().severity, core::Severity::Warning);
    EXPECT_EQ(g.items().back().message.rfind("meshes[0].primitives[1]: this face is on a "
                                             "non-manifold edge",
                                             0),
              0u)
        << g.toString();

    // OFF faces keep their lines through OpenMesh, fins included; a polygon's fan shares one.
    core::Diagnostics o;
    ImportedModel offModel;
    auto off =
        importMesh(test::writeScratch("fin.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 "
                                                 "0.5 1\n4 0 1 2 3\n  3 0 2 4\n"),
                   o, "fin.off", &offModel);
    ASSERT_TRUE(off) << o.toString();
    ASSERT_EQ(off->triangleCount(), 3u);
    EXPECT_EQ(offModel.placeOfTriangle(1).first.line, 8);
    EXPECT_EQ(offModel.placeOfTriangle(2).first.toString(), "fin.off:9:3");
    ASSERT_TRUE(reportNonManifoldEdge(offModel, *off, o, true));
    EXPECT_EQ(o.items().back().location.line, 8);

    // A manifold mesh reports nothing.
    core::Diagnostics none;
    ImportedModel tetraModel;
    auto tetra = importMesh(test::referenceMeshes() / "tetra.ply", none, {}, &tetraModel);
    ASSERT_TRUE(tetra);
    EXPECT_FALSE(reportNonManifoldEdge(tetraModel, *tetra, none, true));
    EXPECT_TRUE(none.empty()) << none.toString();
}
