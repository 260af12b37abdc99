// A file names only its own package and the ones its package's manifest declares: template
// parents and asset values (TemplateLibrary::check), entity templates and asset overrides
// (checkScene); undeclared packages and packages outside every root are unrestricted.

#include "TestWorld.h"

#include "runtime/io/PackageFileSystem.h"
#include "runtime/io/Project.h"
#include "runtime/scene/Scene.h"

#include <filesystem>
#include <fstream>

using namespace kage;
namespace fs = std::filesystem;

namespace {

/** Packages Base (a mesh), Game (depends on Base) and Extra, in a temporary root. */
io::PackageFileSystem gameFiles() {
    fs::path root = fs::path(testing::TempDir()) / "kage-package-rules";
    fs::remove_all(root);
    for (const char* package : {"Base", "Game", "Extra"})
        fs::create_directories(root / package / "meshes");
    for (const char* package : {"Base", "Extra"})
        std::ofstream(root / package / "meshes/box.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    io::PackageFileSystem files;
    files.addRoot(root.string());
    files.declareDependencies("Game", {"Base"});
    return files;
}

int countContaining(const core::Diagnostics& d, const std::string& text) {
    int n = 0;
    for (const core::Diagnostic& item : d.items())
        n += item.message.find(text) != std::string::npos ? 1 : 0;
    return n;
}

} // namespace

TEST(PackageRules, MayUseItselfAndWhatItDeclares) {
    io::PackageFileSystem files = gameFiles();
    EXPECT_TRUE(files.mayUse("Game", "Game"));
    EXPECT_TRUE(files.mayUse("Game", "Base"));
    EXPECT_FALSE(files.mayUse("Game", "Extra"));
    EXPECT_TRUE(files.mayUse("Extra", "Game")); // no declaration: unrestricted
    EXPECT_TRUE(files.mayUse("", "Extra"));     // a file outside every package
    EXPECT_EQ(files.packageOfFile("Game/scenes/Level.kscene"), "Game");
    EXPECT_EQ(files.packageOfFile(files.roots().front() + "/Game/scenes/Level.kscene"), "Game");
    EXPECT_EQ(files.packageOfFile("/nowhere/Level.kscene"), "");
    auto error = files.checkUse("Game", "Extra/meshes/box.obj");
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("package `Game` does not depend on `Extra`"), std::string::npos);
}

TEST(PackageRules, TemplatesNameOnlyDeclaredPackages) {
    test::TestWorld world;
    io::PackageFileSystem files = gameFiles();
    world.addTemplate(
        "Base",
        R"(<template name="Thing"><component name="Transform" type="Transform"/></template>)");
    world.addTemplate(
        "Extra",
        R"(<template name="Thing"><component name="Transform" type="Transform"/></template>)");
    world.addTemplate(
        "Game",
        R"(<template name="Good"><parent name="Base/Thing"/><component name="Mesh" type="Mesh"><property name="mesh" value="Base/meshes/box.obj"/></component></template>)");
    world.addTemplate(
        "Game",
        R"(<template name="Bad"><parent name="Extra/Thing"/><component name="Mesh" type="Mesh"><property name="mesh" value="Extra/meshes/box.obj"/></component></template>)");
    core::Diagnostics unchecked;
    world.templates.check(unchecked);
    EXPECT_FALSE(unchecked.hasErrors()) << unchecked.toString();
    core::Diagnostics d;
    world.templates.check(d, &files);
    EXPECT_EQ(d.errorCount(), 2) << d.toString();
    EXPECT_EQ(countContaining(d, "parent `Extra/Thing`: package `Game` does not depend on `Extra`"),
              1)
        << d.toString();
    EXPECT_EQ(countContaining(d, "`Extra/meshes/box.obj`: package `Game` does not depend on"), 1)
        << d.toString();
}

TEST(PackageRules, ScenesNameOnlyDeclaredPackages) {
    test::TestWorld world;
    io::PackageFileSystem files = gameFiles();
    world.addTemplate(
        "Base",
        R"(<template name="Prop"><component name="Transform" type="Transform"/><component name="Mesh" type="Mesh"/></template>)");
    world.addTemplate(
        "Extra",
        R"(<template name="Prop"><component name="Transform" type="Transform"/></template>)");
    core::Diagnostics d;
    std::string xml = R"(<scene name="S"><entities>
<entity name="A" template="Base/Prop"><component name="Mesh"><property name="mesh" value="Extra/meshes/box.obj"/></component></entity>
<entity name="B" template="Extra/Prop"/>
<entity name="C" template="Base/Prop"><component name="Mesh"><property name="mesh" value="Base/meshes/box.obj"/></component></entity>
</entities></scene>)";
    auto document = io::parseXml(xml, "Level.kscene", d);
    ASSERT_TRUE(document);
    auto scene = scene::sceneFromXml(*document, d);
    ASSERT_TRUE(scene) << d.toString();
    scene->path = "Game/scenes/Level.kscene";
    scene::checkScene(*scene, world.templates, &files, d);
    ASSERT_EQ(d.errorCount(), 2) << d.toString();
    EXPECT_EQ(d.items()[0].location.line, 2);
    EXPECT_NE(d.items()[0].message.find("`Extra/meshes/box.obj`"), std::string::npos);
    EXPECT_EQ(d.items()[1].location.line, 3);
    EXPECT_NE(d.items()[1].message.find("template `Extra/Prop`: package `Game`"),
              std::string::npos);
    // The same scene outside every package may name any package.
    core::Diagnostics loose;
    scene->path = "/nowhere/Level.kscene";
    scene::checkScene(*scene, world.templates, &files, loose);
    EXPECT_FALSE(loose.hasErrors()) << loose.toString();
}

TEST(PackageRules, DependencyCyclesAreReportedOnceAtTheClosingDependency) {
    io::PackageManifest a{"A", "A/package.kpackage", {"B"}, {{"A/package.kpackage", 3, 17}}};
    io::PackageManifest b{"B", "B/package.kpackage", {"C"}, {{"B/package.kpackage", 3, 17}}};
    io::PackageManifest c{"C", "C/package.kpackage", {"A"}, {{"C/package.kpackage", 3, 17}}};
    io::PackageManifest d{"D", "D/package.kpackage", {"A"}, {{"D/package.kpackage", 3, 17}}};
    core::Diagnostics diagnostics;
    io::checkDependencyCycles({a, b, c, d}, diagnostics);
    ASSERT_EQ(diagnostics.errorCount(), 1) << diagnostics.toString();
    EXPECT_EQ(diagnostics.items()[0].location.file, "C/package.kpackage");
    EXPECT_EQ(diagnostics.items()[0].message, "package dependency cycle: A → B → C → A");
    core::Diagnostics none;
    io::checkDependencyCycles({d, a}, none);
    EXPECT_FALSE(none.hasErrors());
}
