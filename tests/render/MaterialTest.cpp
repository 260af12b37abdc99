// Material files: inheritance of textures, parameters, states and passes (thesis listings
// 13-16), shared state blocks, and located errors.

#include "runtime/render/Material.h"
#include "runtime/io/PackageFileSystem.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace kage;
using namespace kage::render;

namespace {

class MaterialTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_root = std::filesystem::temp_directory_path() /
                 ("kage-material-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(m_root / "Test" / "materials");
        m_files.addRoot(std::string(KAGE_SOURCE_DIR) + "/packages");
        m_files.addRoot(m_root.string());
    }
    void TearDown() override { std::filesystem::remove_all(m_root); }
    void write(const std::string& name, const std::string& body) {
        std::ofstream(m_root / "Test" / "materials" / name)
            << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            << body;
    }
    std::filesystem::path m_root;
    io::PackageFileSystem m_files;
};

TEST_F(MaterialTest, ShippedStoneInheritsLitAndOverridesItsAliases) {
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    const Material* stone = library.load("Base/materials/Stone.kmaterial", d);
    ASSERT_TRUE(stone) << d.toString();
    ASSERT_EQ(stone->lineage.size(), 2u);
    EXPECT_EQ(stone->lineage[1], "Base/materials/Lit.kmaterial");
    EXPECT_EQ(stone->texture("diffuse")->file, "Base/textures/stone.png");
    EXPECT_EQ(stone->texture("map")->file, "Base/textures/black.png"); // inherited
    EXPECT_FLOAT_EQ(stone->number("specularPower", 0), 16);
    EXPECT_FLOAT_EQ(stone->number("glowStrength", 0), 1);
    ASSERT_EQ(stone->passes.size(), 1u);
    EXPECT_EQ(stone->passes[0].fragment, "Base/shaders/lit.frag");
    EXPECT_EQ(stone->states.culling, Culling::Back);
}

TEST_F(MaterialTest, OverriddenStateChangesOnlyThatState) {
    // Listing 15: NewMaterialName2 : BaseMaterialName { States { cullMode = none } }
    write("Base.kmaterial", R"(<material parent="Base/materials/Lit.kmaterial">
    <states blending="alpha" sort="transparent" depthWrite="false"/>
</material>
)");
    write("NoCull.kmaterial", R"(<material parent="Test/materials/Base.kmaterial">
    <states culling="none"/>
</material>
)");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    const Material* m = library.load("Test/materials/NoCull.kmaterial", d);
    ASSERT_TRUE(m) << d.toString();
    EXPECT_EQ(m->states.culling, Culling::None);
    EXPECT_EQ(m->states.blending, Blending::Alpha);
    EXPECT_EQ(m->states.sort, SortType::Transparent);
    EXPECT_FALSE(m->states.depthWrite);
    EXPECT_EQ(m->lineage.size(), 3u);
}

TEST_F(MaterialTest, SharedStateBlockIsDefinedOnceAndInheritedByTwoMaterials) {
    // Listing 16: States CommonState { cullMode = none }; two materials `States : CommonState {}`.
    write("Common.kmaterial", R"(<material abstract="true">
    <stateBlock name="CommonState" culling="none"/>
    <stateBlock name="Glass" parent="#CommonState" blending="alpha" sort="transparent"/>
</material>
)");
    write("A.kmaterial", R"(<material parent="Base/materials/Lit.kmaterial">
    <states parent="Test/materials/Common.kmaterial#CommonState"/>
</material>
)");
    write("B.kmaterial", R"(<material parent="Base/materials/Stone.kmaterial">
    <states parent="Test/materials/Common.kmaterial#Glass" depthWrite="false"/>
</material>
)");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    const Material* a = library.load("Test/materials/A.kmaterial", d);
    const Material* b = library.load("Test/materials/B.kmaterial", d);
    ASSERT_TRUE(a && b) << d.toString();
    EXPECT_EQ(a->states.culling, Culling::None);
    EXPECT_EQ(a->states.blending, Blending::None);
    EXPECT_EQ(b->states.culling, Culling::None); // through Glass -> CommonState
    EXPECT_EQ(b->states.blending, Blending::Alpha);
    EXPECT_FALSE(b->states.depthWrite);
    EXPECT_EQ(b->texture("diffuse")->file, "Base/textures/stone.png");
    // The shipped blocks: AlphaTest inherits DoubleSided within Base/materials/States.kmaterial.
    const Material* alphaTest = library.load("Base/materials/LitAlphaTest.kmaterial", d);
    ASSERT_TRUE(alphaTest) << d.toString();
    EXPECT_EQ(alphaTest->states.culling, Culling::None);
    EXPECT_EQ(alphaTest->states.sort, SortType::AlphaTest);
    ASSERT_EQ(alphaTest->passes.size(), 1u);
    ASSERT_EQ(alphaTest->passes[0].defines.size(), 1u);
    EXPECT_EQ(alphaTest->passes[0].defines[0].first, "ALPHA_TEST");
    EXPECT_EQ(alphaTest->passes[0].vertex,
              "Base/shaders/lit.vert"); // the pass keeps its inherited shaders
}

TEST_F(MaterialTest, PassesOverrideByNameAndAddByNewName) {
    write("TwoPass.kmaterial", R"(<material parent="Base/materials/Lit.kmaterial">
    <pass name="lit" fragment="Base/shaders/unlit.frag"/>
    <pass name="outline" vertex="Base/shaders/lit.vert" fragment="Base/shaders/lit.frag" lighting="false"/>
</material>
)");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    const Material* m = library.load("Test/materials/TwoPass.kmaterial", d);
    ASSERT_TRUE(m) << d.toString();
    ASSERT_EQ(m->passes.size(), 2u);
    EXPECT_EQ(m->passes[0].vertex, "Base/shaders/lit.vert");
    EXPECT_EQ(m->passes[0].fragment, "Base/shaders/unlit.frag");
    EXPECT_FALSE(m->passes[1].lighting);
}

TEST_F(MaterialTest, InheritanceCycleIsReportedAtTheParentAttribute) {
    write("X.kmaterial", "<material parent=\"Test/materials/Y.kmaterial\"/>\n");
    write("Y.kmaterial", "<material parent=\"Test/materials/X.kmaterial\"/>\n");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    EXPECT_FALSE(library.load("Test/materials/X.kmaterial", d));
    ASSERT_TRUE(d.hasErrors());
    std::string text = d.toString();
    EXPECT_NE(text.find("Test/materials/Y.kmaterial:2:"), std::string::npos) << text;
    EXPECT_NE(text.find("inherits from itself"), std::string::npos) << text;
}

TEST_F(MaterialTest, UnknownStateBlockNamesTheBlocksThatExist) {
    write("Bad.kmaterial", R"(<material parent="Base/materials/Lit.kmaterial">
    <states parent="Base/materials/States.kmaterial#Transparnt"/>
</material>
)");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    EXPECT_FALSE(library.load("Test/materials/Bad.kmaterial", d));
    std::string text = d.toString();
    EXPECT_NE(text.find("Test/materials/Bad.kmaterial:3:"), std::string::npos) << text;
    EXPECT_NE(text.find("Transparent"), std::string::npos) << text; // listed among the known blocks
}

TEST_F(MaterialTest, SchemaViolationsAndMissingParentsAreLocated) {
    write("Enum.kmaterial", R"(<material parent="Base/materials/Lit.kmaterial">
    <states culling="sideways"/>
</material>
)");
    write("Orphan.kmaterial", R"(<material parent="Test/materials/Missing.kmaterial"/>
)");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    EXPECT_FALSE(library.load("Test/materials/Enum.kmaterial", d));
    EXPECT_NE(d.toString().find("Test/materials/Enum.kmaterial:3"), std::string::npos)
        << d.toString();
    core::Diagnostics d2;
    EXPECT_FALSE(library.load("Test/materials/Orphan.kmaterial", d2));
    EXPECT_NE(d2.toString().find("Test/materials/Orphan.kmaterial:2:"), std::string::npos)
        << d2.toString();
    EXPECT_NE(d2.toString().find("Missing.kmaterial"), std::string::npos);
}

TEST_F(MaterialTest, MaterialWithoutAnyPassIsAnError) {
    write("Empty.kmaterial", "<material/>\n");
    MaterialLibrary library(m_files);
    core::Diagnostics d;
    EXPECT_FALSE(library.load("Test/materials/Empty.kmaterial", d));
    EXPECT_NE(d.toString().find("has no pass"), std::string::npos) << d.toString();
}

} // namespace

namespace {

// `kage validate`'s material checks (render::checkMaterial): beyond the schema.
TEST_F(MaterialTest, EveryShippedMaterialPassesTheSemanticChecks) {
    int checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(KAGE_SOURCE_DIR) +
                                                                 "/packages/Base/materials")) {
        core::Diagnostics d;
        checkMaterial(m_files, "Base/materials/" + entry.path().filename().string(), d);
        EXPECT_TRUE(d.empty()) << d.toString();
        ++checked;
    }
    EXPECT_GT(checked, 10);
}

TEST_F(MaterialTest, SemanticChecksLocateMissingFilesUnknownAliasesAndShaders) {
    write("Bad.kmaterial", "<material parent=\"Base/materials/Lit.kmaterial\">\n"
                           "    <texture alias=\"diffuse\" file=\"Base/textures/nope.png\"/>\n"
                           "    <texture alias=\"glitter\" file=\"Base/textures/stone.png\"/>\n"
                           "    <pass name=\"extra\" vertex=\"Base/shaders/lit.vert\" "
                           "fragment=\"Test/shaders/missing.frag\"/>\n"
                           "</material>\n");
    core::Diagnostics d;
    checkMaterial(m_files, "Test/materials/Bad.kmaterial", d);
    ASSERT_EQ(d.errorCount(), 3) << d.toString();
    std::string text = d.toString();
    EXPECT_NE(text.find("Test/materials/Bad.kmaterial:3:"), std::string::npos)
        << text; // (line 1: the XML declaration)
    EXPECT_NE(text.find("`Base/textures/nope.png` not found"), std::string::npos) << text;
    EXPECT_NE(text.find("Test/materials/Bad.kmaterial:4:"), std::string::npos) << text;
    EXPECT_NE(text.find("alias `glitter` is not sampled"), std::string::npos) << text;
    EXPECT_NE(text.find("Test/materials/Bad.kmaterial:5:"), std::string::npos) << text;
    EXPECT_NE(text.find("Test/shaders/missing.frag"), std::string::npos) << text;
    EXPECT_EQ(text.find("boxAttenuation"), std::string::npos)
        << "the renderer's own samplers are not aliases";
}

TEST_F(MaterialTest, SemanticChecksCoverCubeMapsParentsAndStateBlocks) {
    write("Sky.kmaterial", "<material parent=\"Base/materials/Sky.kmaterial\">\n"
                           "    <texture alias=\"sky\" file=\"Base/textures/stone.png\"/>\n"
                           "</material>\n");
    write("Orphan.kmaterial", "<material parent=\"Test/materials/Nobody.kmaterial\"/>\n");
    write("Block.kmaterial", "<material parent=\"Base/materials/Lit.kmaterial\">\n"
                             "    <states parent=\"Base/materials/States.kmaterial#Nope\"/>\n"
                             "</material>\n");
    for (const auto& [file, expected] :
         {std::pair{"Sky", "Sky.kmaterial:3:"}, std::pair{"Orphan", "Orphan.kmaterial:2:"},
          std::pair{"Block", "Block.kmaterial:3:"}}) {
        core::Diagnostics d;
        checkMaterial(m_files, std::string("Test/materials/") + file + ".kmaterial", d);
        EXPECT_TRUE(d.hasErrors()) << file;
        EXPECT_NE(d.toString().find(expected), std::string::npos) << d.toString();
    }
}

} // namespace
