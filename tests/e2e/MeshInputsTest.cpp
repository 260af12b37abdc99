// `kage mesh` and `kage cut` read meshes exactly as they are written (issue 13, item 4): what the
// importer refuses, the commands refuse with a located message; what it locates, they print.
#include "Run.h"

#include <filesystem>
#include <regex>

using kage::test::runKage;

namespace {

const std::string kCorpus = KAGE_SOURCE_DIR "/tests/geometry/fuzz-corpus/";

} // namespace

TEST(MeshInputs, AByteOrderMarkDoesNotShiftTheIndices) {
    auto r = runKage("mesh " + kCorpus + "bom_tetra.obj --report json");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    // The tetrahedron (0,0,0)-(1,0,0)-(0,1,0)-(0,0,1); shifted, it was another solid.
    EXPECT_NE(r.out.find("\"closed\":true"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"min\":[0,0,0],\"max\":[1,1,1]"), std::string::npos) << r.out;
}

TEST(MeshInputs, WhatIsNotAMeshIsRefusedWithALocatedError) {
    const std::regex located(R"(^[^:\n]+:[0-9]+:[0-9]+: error: .+\n)");
    for (const char* name :
         {"utf16_triangle.obj", "png_as_mesh.obj", "utf16_tetra.off", "points_and_lines.obj",
          "no_faces.off", "nan_vertex.off", "inf_normal.ply"}) {
        auto r = runKage(std::string("mesh ") + kCorpus + name);
        EXPECT_EQ(r.exitCode, 1) << name << "\n" << r.out;
        EXPECT_TRUE(std::regex_search(r.err, located)) << name << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << name << ": " << r.out;
    }
    // A cut of a file without triangles says where, before any cutting.
    auto cut = runKage("cut " + kCorpus + "points_and_lines.obj --plane 0,0,0,1,0,0 --out " +
                       testing::TempDir() + "kage-mesh-inputs-cut");
    EXPECT_EQ(cut.exitCode, 1);
    EXPECT_NE(cut.err.find("points_and_lines.obj:5:3: error: the file has no triangles"),
              std::string::npos)
        << cut.err;
}

TEST(MeshInputs, ANonManifoldEdgeIsShownAtItsFirstFace) {
    auto obj = runKage("mesh " + kCorpus + "nonmanifold.obj");
    EXPECT_EQ(obj.exitCode, 0) << obj.err;
    EXPECT_NE(obj.err.find("nonmanifold.obj:11:1: warning: this face is on a non-manifold edge"),
              std::string::npos)
        << obj.err;
    auto gltf = runKage("mesh " + kCorpus + "nonmanifold_fin.gltf");
    EXPECT_EQ(gltf.exitCode, 0) << gltf.err;
    EXPECT_NE(gltf.err.find("warning: meshes[0].primitives[1]: this face is on a non-manifold"),
              std::string::npos)
        << gltf.err;
}
