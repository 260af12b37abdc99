// `kage validate` refuses everything `kage play` refuses, with the same located first error: every
// case below is a small tree (packages + a project) generated into a temporary folder, and both
// commands run on it. The valid tree and the shipped project pass both.

#include "Run.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>

using kage::test::runKage;
namespace fs = std::filesystem;

namespace {

const std::string kSource = KAGE_SOURCE_DIR;
const std::regex kLocatedError(R"(^[^:\n]+:[0-9]+:[0-9]+: error: .+$)");
const std::string kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

using Tree = std::map<std::string, std::string>; // relative path → content

/** The project file, with `extra` lines after its packages (line 5 on). */
std::string project(const std::string& extra,
                    const std::string& startScene = "Game/scenes/Level.kscene") {
    return kHeader + "<project name=\"Game\" startScene=\"" + startScene + "\">\n" +
           "    <package name=\"Common\"/>\n"
           "    <package name=\"Game\"/>\n" +
           extra + "    <setting name=\"gravity\" value=\"0 -9.81 0\"/>\n</project>\n";
}

/** A valid game: package Common (a template, a mesh) and package Game (a scene) using it. */
Tree validTree() {
    Tree tree;
    tree["packages/Common/package.kpackage"] =
        kHeader + "<package name=\"Common\" version=\"1\"/>\n";
    tree["packages/Common/templates/Thing.ktemplate"] =
        kHeader + "<template name=\"Thing\">\n"
                  "    <component name=\"Transform\" type=\"Transform\"/>\n"
                  "</template>\n";
    tree["packages/Common/templates/Prop.ktemplate"] =
        kHeader + "<template name=\"Prop\">\n"
                  "    <parent name=\"Common/Thing\"/>\n"
                  "    <component name=\"Mesh\" type=\"Mesh\"/>\n"
                  "</template>\n";
    tree["packages/Common/meshes/box.obj"] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    tree["packages/Game/package.kpackage"] = kHeader + "<package name=\"Game\" version=\"1\">\n"
                                                       "    <dependency name=\"Common\"/>\n"
                                                       "</package>\n";
    tree["packages/Game/scenes/Level.kscene"] =
        kHeader + "<scene name=\"Level\">\n"
                  "    <entities>\n"
                  "        <entity name=\"A\" template=\"Common/Thing\"/>\n"
                  "        <entity name=\"B\" template=\"Common/Prop\">\n"
                  "            <component name=\"Mesh\">\n"
                  "                <property name=\"mesh\" value=\"Common/meshes/box.obj\"/>\n"
                  "            </component>\n"
                  "        </entity>\n"
                  "    </entities>\n"
                  "</scene>\n";
    tree["projects/Game/Game.kproject"] = project("");
    return tree;
}

struct Case {
    std::string name;
    Tree changes;        // replaces (or, when empty, removes) files of the valid tree
    std::string where;   // the expected location: "PATH-SUFFIX:LINE:COL"
    std::string message; // a part of the expected message
    std::string scene;   // play --scene, and validate this file too (package path), or ""
};

std::vector<Case> cases() {
    std::vector<Case> all;
    all.push_back({"scene-root-is-template",
                   {{"packages/Game/scenes/Level.kscene",
                     kHeader + "<template name=\"Level\">\n"
                               "    <component name=\"Transform\" type=\"Transform\"/>\n"
                               "</template>\n"}},
                   "packages/Game/scenes/Level.kscene:2:1",
                   "expected a <scene> file, found <template>",
                   "Game/scenes/Level.kscene"});
    all.push_back(
        {"start-scene-is-template",
         {{"projects/Game/Game.kproject", project("", "Common/templates/Thing.ktemplate")}},
         "projects/Game/Game.kproject:2:22",
         "is a template, not a scene",
         ""});
    all.push_back(
        {"missing-module",
         {{"projects/Game/Game.kproject", project("    <!-- a module nobody built -->\n"
                                                  "    <module name=\"NoSuchModule\"/>\n")}},
         "projects/Game/Game.kproject:6:13",
         "NoSuchModule",
         ""});
    all.push_back(
        {"dependency-cycle",
         {{"packages/Common/package.kpackage", kHeader + "<package name=\"Common\" version=\"1\">\n"
                                                         "    <dependency name=\"Game\"/>\n"
                                                         "</package>\n"}},
         "packages/Game/package.kpackage:3:17",
         "package dependency cycle: Common → Game → Common",
         ""});
    all.push_back(
        {"manifest-name-differs",
         {{"packages/Game/package.kpackage", kHeader + "<package name=\"Gaem\" version=\"1\">\n"
                                                       "    <dependency name=\"Common\"/>\n"
                                                       "</package>\n"}},
         "packages/Game/package.kpackage:2:10",
         "the manifest names package `Gaem`, but its folder is `Game`",
         ""});
    all.push_back({"missing-manifest",
                   {{"packages/Game/package.kpackage", ""}},
                   "projects/Game/Game.kproject:4:14",
                   "package `Game` has no manifest",
                   ""});
    all.push_back({"duplicate-package",
                   {{"projects/Game/Game.kproject", project("    <package name=\"Common\"/>\n")}},
                   "projects/Game/Game.kproject:5:14",
                   "package `Common` is listed twice (first on line 3)",
                   ""});
    all.push_back({"dependency-not-in-project",
                   {{"projects/Game/Game.kproject",
                     kHeader + "<project name=\"Game\" startScene=\"Game/scenes/Level.kscene\">\n"
                               "    <package name=\"Game\"/>\n</project>\n"}},
                   "projects/Game/Game.kproject:3:14",
                   "package `Game` depends on `Common`, which the project does not list",
                   ""});
    std::string noDependency = kHeader + "<package name=\"Game\" version=\"1\"/>\n";
    all.push_back({"template-from-undeclared-package",
                   {{"packages/Game/package.kpackage", noDependency}},
                   "packages/Game/scenes/Level.kscene:4:9",
                   "`Common/Thing`: package `Game` does not depend on `Common`",
                   ""});
    all.push_back({"asset-from-undeclared-package",
                   {{"packages/Game/package.kpackage", noDependency},
                    {"packages/Game/templates/Crate.ktemplate",
                     kHeader + "<template name=\"Crate\">\n"
                               "    <component name=\"Transform\" type=\"Transform\"/>\n"
                               "    <component name=\"Mesh\" type=\"Mesh\"/>\n"
                               "</template>\n"},
                    {"packages/Game/scenes/Level.kscene",
                     kHeader + "<scene name=\"Level\">\n"
                               "    <entities>\n"
                               "        <entity name=\"B\" template=\"Game/Crate\">\n"
                               "            <component name=\"Mesh\">\n"
                               "                <property name=\"mesh\" "
                               "value=\"Common/meshes/box.obj\"/>\n"
                               "            </component>\n"
                               "        </entity>\n"
                               "    </entities>\n"
                               "</scene>\n"}},
                   "packages/Game/scenes/Level.kscene:6:39",
                   "`Common/meshes/box.obj`: package `Game` does not depend on `Common`",
                   ""});
    all.push_back({"trigger-command-unknown-entity",
                   {{"packages/Game/scenes/Level.kscene",
                     kHeader + "<scene name=\"Level\">\n"
                               "    <entities>\n"
                               "        <entity name=\"A\" template=\"Common/Thing\">\n"
                               "            <component name=\"Trigger\" type=\"TriggerVolume\">\n"
                               "                <property name=\"onLeave\" "
                               "value=\"Nobody.Health.Heel 10\"/>\n"
                               "            </component>\n"
                               "        </entity>\n"
                               "    </entities>\n"
                               "</scene>\n"}},
                   "packages/Game/scenes/Level.kscene:6:49",
                   "`A.Trigger.onLeave`: unknown entity `Nobody`",
                   ""});
    all.push_back({"parent-from-undeclared-package",
                   {{"packages/Game/package.kpackage", noDependency},
                    {"packages/Game/templates/Crate.ktemplate",
                     kHeader + "<template name=\"Crate\">\n"
                               "    <parent name=\"Common/Prop\"/>\n"
                               "</template>\n"}},
                   "packages/Game/templates/Crate.ktemplate:3:13",
                   "parent `Common/Prop`: package `Game` does not depend on `Common`",
                   ""});
    all.push_back({"non-finite-mesh",
                   {{"packages/Common/meshes/box.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}},
                   "Common/meshes/box.obj:2:3",
                   "finite",
                   ""});
    all.push_back({"non-finite-setting",
                   {{"projects/Game/Game.kproject",
                     project("    <setting name=\"gravity\" value=\"nan nan nan\"/>\n")}},
                   "projects/Game/Game.kproject:5:29",
                   "setting `gravity`: `nan` is not a finite number",
                   ""});
    all.push_back({"infinite-setting",
                   {{"projects/Game/Game.kproject",
                     project("    <setting name=\"wind\" value=\"1e999 0 0\"/>\n")}},
                   "projects/Game/Game.kproject:5:26",
                   "setting `wind`: `1e999` is not a finite number",
                   ""});
    return all;
}

fs::path writeTree(const std::string& name, Tree tree, const Tree& changes) {
    for (const auto& [path, content] : changes) {
        if (content.empty())
            tree.erase(path);
        else
            tree[path] = content;
    }
    fs::path root = fs::path(testing::TempDir()) / "kage-parity" / name;
    fs::remove_all(root);
    for (const auto& [path, content] : tree) {
        fs::create_directories((root / path).parent_path());
        std::ofstream(root / path, std::ios::binary) << content;
    }
    return fs::canonical(root);
}

std::string firstLine(const std::string& text) {
    return text.substr(0, text.find('\n'));
}

} // namespace

TEST(ValidatePlayParity, TheValidTreePassesBoth) {
    fs::path root = writeTree("valid", validTree(), {});
    std::string project = (root / "projects/Game/Game.kproject").string();
    auto validate = runKage("validate " + project);
    EXPECT_EQ(validate.exitCode, 0) << validate.err;
    auto play = runKage("play " + (root / "projects/Game").string() + " --headless --ticks 1");
    EXPECT_EQ(play.exitCode, 0) << play.err;
    auto all = runKage("validate " + root.string());
    EXPECT_EQ(all.exitCode, 0) << all.err;
}

TEST(ValidatePlayParity, EveryMalformedCaseIsRefusedByBothWithTheSameFirstError) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        fs::path root = writeTree(c.name, validTree(), c.changes);
        std::string project = (root / "projects/Game/Game.kproject").string();
        std::string sceneArgument = c.scene.empty() ? "" : " --scene " + c.scene;
        auto play = runKage("play " + (root / "projects/Game").string() + sceneArgument +
                            " --headless --ticks 1");
        auto validate = runKage("validate " + project);
        EXPECT_EQ(play.exitCode, 1) << play.out << play.err;
        EXPECT_EQ(validate.exitCode, 1) << validate.err;
        std::string first = firstLine(play.err);
        EXPECT_TRUE(std::regex_match(first, kLocatedError)) << first;
        EXPECT_EQ(firstLine(validate.err), first) << validate.err;
        EXPECT_NE(first.find(c.where + ": error: "), std::string::npos)
            << first << "\nexpected at " << c.where;
        EXPECT_NE(first.find(c.message), std::string::npos) << first;
        // The offending Kage file on its own is refused with the same error too (a mesh is
        // named by its package path, and is no file validate takes on its own).
        fs::path offending = root / c.where.substr(0, c.where.find(':'));
        if (offending.extension() != ".kproject" && fs::exists(offending)) {
            auto alone = runKage("validate " + offending.string());
            EXPECT_EQ(alone.exitCode, 1) << alone.err;
            EXPECT_NE(alone.err.find(first), std::string::npos) << alone.err;
        }
    }
}

TEST(ValidatePlayParity, TheShippedProjectPassesBoth) {
    std::string project = kSource + "/projects/SilenceOfNight";
    auto validate = runKage("validate " + project);
    EXPECT_EQ(validate.exitCode, 0) << validate.err;
    auto play = runKage("play " + project + " --headless --ticks 1");
    EXPECT_EQ(play.exitCode, 0) << play.err;
    for (const char* scene :
         {"Reference/scenes/Patrols.kscene", "Reference/scenes/Triggers.kscene",
          "Reference/scenes/RenderParticles.kscene", "Reference/scenes/RenderWater.kscene"}) {
        auto r = runKage("play " + project + " --scene " + scene + " --headless --ticks 1");
        EXPECT_EQ(r.exitCode, 0) << scene << "\n" << r.err;
    }
}
