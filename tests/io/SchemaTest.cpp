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

std::string entitiesWithUnknownAttributes(int entities, int attributes) {
    std::string text = "<scene name=\"S\">\n    <entities>\n";
    for (int e = 0; e < entities; ++e) {
        text += "        <entity name=\"E" + std::to_string(e) + "\" template=\"A/B\"";
        for (int a = 0; a < attributes; ++a)
            text += " x" + std::to_string(a) + "=\"1\"";
        text += "/>\n";
    }
    return text + "    </entities>\n</scene>\n";
}

TEST(Schema, ErrorsOfOneKindOnOneElementAreSummarised) {
    core::Diagnostics d;
    EXPECT_FALSE(io::loadKageText(entitiesWithUnknownAttributes(1, 200), "s.kscene", "scene", d));
    ASSERT_EQ(d.errorCount(), 3) << d.toString();
    EXPECT_EQ(d.items()[0].location.line, 3);
    EXPECT_NE(d.items()[0].message.find("'x0'"), std::string::npos) << d.items()[0].message;
    EXPECT_NE(d.items()[2].message.find("'x2'"), std::string::npos) << d.items()[2].message;
    ASSERT_EQ(d.items().size(), 4u);
    EXPECT_EQ(d.items()[3].severity, core::Severity::Note);
    EXPECT_EQ(d.items()[3].toString(),
              "s.kscene:3:9: note: … and 197 more errors of the same kind on element `entity`");
}

TEST(Schema, AFloodOfErrorsStopsValidation) {
    // 4,000 elements × 200 unknown attributes: 800,000 errors for libxml2 to raise one by one.
    // Validation stops after a bounded number; the first 100 are shown, the rest summarised.
    core::Diagnostics d;
    EXPECT_FALSE(
        io::loadKageText(entitiesWithUnknownAttributes(4000, 200), "s.kscene", "scene", d));
    EXPECT_EQ(d.errorCount(), 100);
    std::string all = d.toString();
    EXPECT_NE(all.find("note: schema validation stopped after 2000 errors"), std::string::npos)
        << all.substr(all.size() - 400);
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
