#include "runtime/geometry/MeshImport.h"
#include "runtime/geometry/Primitives.h"

#include "TestFiles.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace kage;
using namespace kage::geometry;

namespace {

std::string decodeBase64(const std::string& text) {
    std::string out;
    int value = 0, bits = 0;
    for (char c : text) {
        int d = c >= 'A' && c <= 'Z'   ? c - 'A'
                : c >= 'a' && c <= 'z' ? c - 'a' + 26
                : c >= '0' && c <= '9' ? c - '0' + 52
                : c == '+'             ? 62
                : c == '/'             ? 63
                                       : -1;
        if (d < 0) continue;
        value = (value << 6) | d;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((value >> bits) & 0xff));
        }
    }
    return out;
}

void appendU32(std::string& s, std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s.append(b, 4);
}

/** The .glb twin of a .gltf whose one buffer is a base64 data URI: JSON chunk without the URI, then
 * the BIN chunk. */
/** The fixture without whitespace, so tests can patch it with exact strings. */
std::string minified(const std::string& json) {
    std::string out;
    for (char c : json)
        if (c != ' ' && c != '\n') out += c;
    return out;
}

std::string makeGlb(const std::string& pretty) {
    const std::string gltf = minified(pretty);
    const std::string marker = "\"uri\":\"data:application/octet-stream;base64,";
    std::size_t start = gltf.find(marker);
    std::size_t end = gltf.find('"', start + marker.size());
    std::string bin = decodeBase64(gltf.substr(start + marker.size(), end - start - marker.size()));
    std::string json = gltf.substr(0, start) + "\"name\":\"bin\"" + gltf.substr(end + 1);
    while (json.size() % 4)
        json += ' ';
    while (bin.size() % 4)
        bin += '\0';
    std::string glb;
    appendU32(glb, 0x46546C67); // "glTF"
    appendU32(glb, 2);
    appendU32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    appendU32(glb, static_cast<std::uint32_t>(json.size()));
    appendU32(glb, 0x4E4F534A); // "JSON"
    glb += json;
    appendU32(glb, static_cast<std::uint32_t>(bin.size()));
    appendU32(glb, 0x004E4942); // "BIN\0"
    glb += bin;
    return glb;
}

void expectCrate(const ImportedModel& model) {
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& crate = model.meshes[0];
    EXPECT_EQ(crate.validate(), "");
    EXPECT_EQ(crate.triangleCount(), 12u);
    EXPECT_EQ(crate.vertexCount(),
              48u); // each primitive brings its own copy of the shared accessors
    ASSERT_EQ(crate.submeshes.size(), 2u);
    EXPECT_EQ(crate.submeshes[0].material, "Wood");
    EXPECT_EQ(crate.submeshes[1].material, "Metal");
    EXPECT_EQ(std::count(crate.triangleSubmesh.begin(), crate.triangleSubmesh.end(), 1u), 4);
    EXPECT_EQ(crate.uv0.size(), crate.vertexCount());
    EXPECT_EQ(crate.skinJoints.size(), crate.vertexCount());
    EXPECT_EQ(crate.skinWeights.size(), crate.vertexCount());
    const Topology& t = crate.topology();
    EXPECT_EQ(t.pointCount(), 8u);
    EXPECT_TRUE(t.isClosed());
    EXPECT_TRUE(t.isManifold());
    EXPECT_NEAR(signedVolume(crate), 1.0, 1e-6);

    ASSERT_EQ(model.materials.size(), 2u);
    EXPECT_EQ(model.materials[0].baseColorTexture, "textures/crate_wood.png");
    EXPECT_EQ(model.materials[1].normalTexture, "textures/crate_metal_normal.png");
    EXPECT_FLOAT_EQ(model.materials[1].baseColorFactor.b, 0.9f);

    ASSERT_EQ(model.nodes.size(), 4u);
    EXPECT_EQ(model.rootNodes, (std::vector<int>{0, 3}));
    EXPECT_EQ(model.nodes[2].name, "Lid");
    EXPECT_EQ(model.nodes[2].parent, 1);
    EXPECT_EQ(glm::vec3(model.nodes[2].world[3]), glm::vec3(0, 0.5f, 0));
    ASSERT_EQ(model.skins.size(), 1u);
    EXPECT_EQ(model.skins[0].joints, (std::vector<int>{1, 2}));
    EXPECT_FLOAT_EQ(model.skins[0].inverseBindMatrices[1][3][1], -0.5f);
    ASSERT_EQ(model.animations.size(), 1u);
    ASSERT_EQ(model.animations[0].channels.size(), 1u);
    const ImportedChannel& c = model.animations[0].channels[0];
    EXPECT_EQ(c.node, 2);
    EXPECT_EQ(c.path, ImportedChannel::Path::Rotation);
    EXPECT_EQ(c.times, (std::vector<float>{0, 1}));
    EXPECT_FLOAT_EQ(c.values[1].w, 0.92387953f);
    EXPECT_FLOAT_EQ(model.animations[0].duration, 1.0f);

    // Flattened: the skinned crate in bind pose plus the copy at x = 3, scaled by 2.
    Mesh all = model.flatten();
    EXPECT_EQ(all.triangleCount(), 24u);
    EXPECT_EQ(all.topology().componentCount(), 2u);
    EXPECT_TRUE(all.topology().isClosed());
    EXPECT_NEAR(signedVolume(all), 1.0 + 8.0, 1e-5);
    float maxX = -1e9f;
    for (const glm::vec3& p : all.positions)
        maxX = std::max(maxX, p.x);
    EXPECT_FLOAT_EQ(maxX, 4.0f);
}

} // namespace

TEST(GltfImport, TwoMaterialsSkinAndAnimation) {
    core::Diagnostics d;
    auto model = importModel(test::referenceMeshes() / "skinned_crate.gltf", d);
    ASSERT_TRUE(model) << d.toString();
    expectCrate(*model);
}

TEST(GltfImport, BinaryGlbGivesTheSameModel) {
    std::string glb = makeGlb(test::readText(test::referenceMeshes() / "skinned_crate.gltf"));
    core::Diagnostics d;
    auto model = importModel(test::writeScratch("skinned_crate.glb", glb), d);
    ASSERT_TRUE(model) << d.toString();
    expectCrate(*model);
}

TEST(GltfImport, BrokenFilesAreErrorsNotCrashes) {
    std::string good = minified(test::readText(test::referenceMeshes() / "skinned_crate.gltf"));
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        std::size_t at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? s : s.replace(at, from.size(), to);
    };
    struct Case {
        std::string text, expect;
    };
    for (const Case& c : std::vector<Case>{
             {good.substr(0, good.size() / 2), "broken.gltf"},
             {"{\n \"asset\": {\"version\": \"2.0\"},\n \"meshes\": [ ,]\n}", "broken.gltf:3:"},
             {replaced("\"count\":24", "\"count\":2400000"), "broken.gltf"},
             {replaced("\"bufferView\":0", "\"bufferView\":0,\"byteOffset\":4000000"),
              "broken.gltf"},
             {replaced("\"indices\":5", "\"indices\":99"), "broken.gltf"},
             {replaced("\"children\":[2]", "\"children\":[0]"), "has a parent"},
             {replaced("\"material\":1", "\"material\":7"), "broken.gltf"},
             {replaced("\"joints\":[1,2]", "\"joints\":[1]"), "but its skin has 1"},
             {replaced("\"node\":2,", "\"node\":9,"), "broken.gltf"},
             {replaced("\"POSITION\":0", "\"POSITION\":3"), "broken.gltf"},
             {"", "broken.gltf"},
         }) {
        core::Diagnostics d;
        EXPECT_FALSE(importModel(test::writeScratch("broken.gltf", c.text), d)) << c.expect;
        EXPECT_TRUE(d.hasErrors());
        EXPECT_NE(d.toString().find(c.expect), std::string::npos) << c.expect << "\n"
                                                                  << d.toString();
    }
    core::Diagnostics d;
    std::string glb = makeGlb(good);
    EXPECT_FALSE(importModel(test::writeScratch("short.glb", glb.substr(0, glb.size() - 40)), d));
    EXPECT_TRUE(d.hasErrors());
}

TEST(GltfImport, ExternalBuffersMustStayInTheFolder) {
    std::string gltf = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":12,\"uri\":"
                       "\"../../../../etc/passwd\"}]}";
    core::Diagnostics d;
    EXPECT_FALSE(importModel(test::writeScratch("escape.gltf", gltf), d));
    EXPECT_TRUE(d.hasErrors());
}
