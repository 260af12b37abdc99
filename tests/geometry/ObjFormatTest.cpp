#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

using namespace kage;
using namespace kage::geometry;

namespace {

Mesh read(const std::string& text, core::Diagnostics& d) {
    std::optional<Mesh> m = readObj(text, "t.obj", d);
    return m ? *m : Mesh{};
}

/** Every triangle corner's attributes, in order: equal for two meshes with the same surface and
 * seams. */
void expectSameCorners(const Mesh& a, const Mesh& b) {
    ASSERT_EQ(a.triangleCount(), b.triangleCount());
    for (std::size_t i = 0; i < a.indices.size(); ++i) {
        std::uint32_t va = a.indices[i], vb = b.indices[i];
        ASSERT_EQ(a.positions[va], b.positions[vb]) << "corner " << i;
        if (!a.uv0.empty()) {
            ASSERT_EQ(a.uv0[va], b.uv0[vb]) << "corner " << i;
        }
        if (!a.normals.empty()) {
            ASSERT_EQ(a.normals[va], b.normals[vb]) << "corner " << i;
        }
    }
    for (std::size_t t = 0; t < a.triangleCount(); ++t)
        ASSERT_EQ(a.submeshes[a.triangleSubmesh[t]], b.submeshes[b.triangleSubmesh[t]])
            << "triangle " << t;
}

} // namespace

TEST(ObjFormat, ReadsCornersGroupsAndMaterials) {
    core::Diagnostics d;
    Mesh m = read(test::readText(test::referenceMeshes() / "cube_seams.obj"), d);
    ASSERT_FALSE(d.hasErrors()) << d.toString();
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_EQ(m.vertexCount(), 24u);
    EXPECT_EQ(m.uv0.size(), 24u);
    EXPECT_EQ(m.normals.size(), 24u);
    ASSERT_EQ(m.submeshes.size(), 2u);
    EXPECT_EQ(m.submeshes[0], (Submesh{"sides", "Wood"}));
    EXPECT_EQ(m.submeshes[1], (Submesh{"caps", "Metal"}));
    EXPECT_EQ(m.triangleSubmesh[7], 0u);
    EXPECT_EQ(m.triangleSubmesh[8], 1u);
    const Topology& t = m.topology();
    EXPECT_EQ(t.pointCount(), 8u);
    EXPECT_EQ(t.edgeCount(), 18u);
    EXPECT_TRUE(t.isClosed());
    EXPECT_TRUE(t.isConsistentlyOriented());
    EXPECT_NEAR(signedVolume(m), 1.0, 1e-12);
}

TEST(ObjFormat, NegativeIndicesAndMissingNormals) {
    core::Diagnostics d;
    Mesh m =
        read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nvn 0 0 1\nv 1 1 0\nf 2//1 4//1 3//1\n", d);
    ASSERT_FALSE(d.hasErrors()) << d.toString();
    EXPECT_EQ(m.triangleCount(), 2u);
    ASSERT_EQ(m.normals.size(), m.vertexCount());
    EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1)); // computed for the corner without vn
    EXPECT_EQ(m.validate(), "");
}

TEST(ObjFormat, ErrorsAreLocatedAndNothingIsHalfLoaded) {
    struct Case {
        std::string text, expect;
    };
    for (const Case& c : std::vector<Case>{
             {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
              "t.obj:4:7: error: position index 4 is out of range"},
             {"v 0 0 0\nv 1 x 0\n", "t.obj:2:5: error: expected a finite number, found `x`"},
             {"v 0 0 0\nv 1 0 0\nf 1 2\n", "t.obj:3:1: error: a face needs at least 3 corners"},
             {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n",
              "t.obj:4:3: error: texture coordinate index 1 is out of range"},
             {"v 0 0\n", "t.obj:1:1: error: `v` needs x y z"},
             {"v 0 0 0\nf 0 1 1\n", "t.obj:2:3: error: position index 0 is out of range"},
             {"v 0 0 nan\n", "t.obj:1:7: error: expected a finite number"},
             {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/2/3/4 2 3\n",
              "t.obj:4:3: error: a face corner has at most three parts"},
         }) {
        core::Diagnostics d;
        EXPECT_FALSE(readObj(c.text, "t.obj", d).has_value()) << c.text;
        EXPECT_NE(d.toString().find(c.expect), std::string::npos) << d.toString();
    }
}

TEST(ObjFormat, WriteSharesPositionsAcrossSeams) {
    core::Diagnostics d;
    Mesh cube = read(test::readText(test::referenceMeshes() / "cube_seams.obj"), d);
    std::string text = writeObj(cube);
    auto count = [&](const std::string& prefix) {
        std::size_t n = 0, pos = 0;
        while ((pos = text.find("\n" + prefix, pos)) != std::string::npos)
            ++n, ++pos;
        return n;
    };
    EXPECT_EQ(count("v "), 8u);
    EXPECT_EQ(count("vt "), 4u);
    EXPECT_EQ(count("vn "), 6u);
    EXPECT_EQ(count("f "), 12u);
    EXPECT_NE(text.find("usemtl Wood"), std::string::npos);
    // Points are numbered in first use: the first face is the file's `f 5/1/5 6/2/5 7/3/5 8/4/5`.
    EXPECT_NE(text.find("\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n"), std::string::npos) << text;
}

TEST(ObjFormat, RoundTripKeepsTopologyAndAttributes) {
    for (Mesh original :
         {makeTorus(1.0f, 0.3f, 24, 12), makeSphere(0.7f, 16, 9), makeBox({1, 2, 3}, 2),
          makeTube(1.0f, 0.5f, 2.0f, 12, 2, {.uvSeams = false})}) {
        original.submeshes.push_back({"second", "Paint"});
        for (std::size_t t = 0; t < original.triangleCount(); t += 3)
            original.triangleSubmesh[t] = 1;
        core::Diagnostics d;
        Mesh back = read(writeObj(original), d);
        ASSERT_FALSE(d.hasErrors()) << d.toString();
        expectSameCorners(original, back);
        EXPECT_EQ(back.vertexCount(), original.vertexCount());
        EXPECT_EQ(back.submeshes.size(), original.submeshes.size());
        const Topology &a = original.topology(), &b = back.topology();
        EXPECT_EQ(a.pointCount(), b.pointCount());
        EXPECT_EQ(a.edgeCount(), b.edgeCount());
        EXPECT_TRUE(b.isClosed());
        // From then on the text is a fixed point: the writer is canonical.
        core::Diagnostics again;
        EXPECT_EQ(writeObj(read(writeObj(back), again)), writeObj(back));
    }
}

TEST(ObjFormat, SaveIsAtomicAndReadable) {
    core::Diagnostics d;
    std::filesystem::path path = test::scratchDir() / "saved_torus.obj";
    ASSERT_TRUE(saveObj(makeTorus(), path.string(), d)) << d.toString();
    Mesh back = read(test::readText(path), d);
    EXPECT_TRUE(back.topology().isClosed());
    EXPECT_FALSE(saveObj(makeTorus(), (test::scratchDir() / "no/such/dir/x.obj").string(), d));
    EXPECT_TRUE(d.hasErrors());
}
