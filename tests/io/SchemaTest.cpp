#include "runtime/io/Schema.h"
#include "runtime/io/KageFile.h"
#include "runtime/io/Project.h"

#include <gtest/gtest.h>

using namespace kage;

TEST(Schema, EveryFileKindHasASchema) {
    io::SchemaSet& schemas = io::SchemaSet::shared();
    for (const char* root : {"project", "package", "scene", "template"})
        EXPECT_TRUE(schemas.knows(root)) << root;
}

TEST(Schema, ViolationsAreLocatedOnTheirLine) {
    core::Diagnostics d;
    auto doc = io::loadKageText("<?xml version=\"1.0\"?>\n<scene name=\"S\">\n    <entities>\n     "
                                "   <entity template=\"A/B\"/>\n"
                                "        <bogus/>\n    </entities>\n</scene>\n",
                                "s.kscene", "scene", d);
    EXPECT_FALSE(doc);
    ASSERT_GE(d.errorCount(), 1);
    EXPECT_EQ(d.items()[0].location.line, 4);
    EXPECT_EQ(d.items()[0].location.column, 9);
    EXPECT_NE(d.items()[0].message.find("name"), std::string::npos);
}

TEST(Schema, WrongRootAndUnknownKinds) {
    core::Diagnostics d;
    EXPECT_FALSE(io::loadKageText("<template name=\"T\"/>", "x.kscene", "scene", d));
    EXPECT_NE(d.toString().find("expected a <scene> file, found <template>"), std::string::npos);
    core::Diagnostics e;
    EXPECT_FALSE(io::loadKageText("<secne name=\"T\"/>", "x.kscene", "", e));
    EXPECT_NE(e.toString().find("did you mean `scene`"), std::string::npos);
}

TEST(Project, LoadsTheDemoManifest) {
    core::Diagnostics d;
    auto file = io::findProjectFile(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight");
    ASSERT_TRUE(file);
    auto project = io::loadProject(*file, d);
    ASSERT_TRUE(project) << d.toString();
    EXPECT_EQ(project->name, "SilenceOfNight");
    EXPECT_EQ(project->packages, (std::vector<std::string>{"Base", "Reference", "SilenceOfNight"}));
    EXPECT_EQ(project->modules, std::vector<std::string>{"ReferenceExample"});
    EXPECT_DOUBLE_EQ(project->fixedStepRate, 60);
    EXPECT_EQ(project->setting("gravity").value(), "0 -9.81 0");
    EXPECT_TRUE(project->fileSystem().exists(project->startScene));
}
