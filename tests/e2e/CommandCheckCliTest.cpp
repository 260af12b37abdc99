// Command lines stored in a scene are checked before play (issue 14 item 3, issue 16 item 1):
// `kage validate` and `kage play` refuse a trigger whose onLeave names an unknown entity and a
// misspelt command, with the same first located error, and pass one whose commands resolve.

#include "Run.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

using kage::test::runKage;
namespace fs = std::filesystem;

namespace {

const std::string kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
const std::regex kLocatedError(R"(^[^:\n]+:[0-9]+:[0-9]+: error: .+$)");

/** A game whose scene has a Player and a trigger Porch with `onLeave` (line 8 of the scene,
 *  the value starting at column 49), and a template trigger value `templateOnEnter`. */
fs::path writeGame(const std::string& name, const std::string& onLeave,
                   const std::string& templateOnEnter = "Player.Health.Heal 1") {
    std::map<std::string, std::string> tree;
    tree["packages/Game/package.kpackage"] = kHeader + "<package name=\"Game\" version=\"1\"/>\n";
    tree["packages/Game/templates/Hero.ktemplate"] =
        kHeader + "<template name=\"Hero\">\n"
                  "    <component name=\"Transform\" type=\"Transform\"/>\n"
                  "    <component name=\"Health\" type=\"Health\"/>\n"
                  "</template>\n";
    tree["packages/Game/templates/Porch.ktemplate"] =
        kHeader +
        "<template name=\"Porch\">\n"
        "    <component name=\"Transform\" type=\"Transform\"/>\n"
        "    <component name=\"Trigger\" type=\"TriggerVolume\">\n"
        "        <property name=\"onEnter\" value=\"" +
        templateOnEnter +
        "\"/>\n"
        "    </component>\n"
        "</template>\n";
    tree["packages/Game/scenes/Level.kscene"] =
        kHeader +
        "<scene name=\"Level\">\n"
        "    <entities>\n"
        "        <entity name=\"Player\" template=\"Game/Hero\"/>\n"
        "        <entity name=\"Porch\" template=\"Game/Porch\">\n"
        "            <component name=\"Trigger\">\n"
        "                <property name=\"extents\" value=\"2 1 1\"/>\n"
        "                <property name=\"onLeave\" value=\"" +
        onLeave +
        "\"/>\n"
        "            </component>\n"
        "        </entity>\n"
        "    </entities>\n"
        "</scene>\n";
    tree["projects/Game/Game.kproject"] =
        kHeader + "<project name=\"Game\" startScene=\"Game/scenes/Level.kscene\">\n"
                  "    <package name=\"Game\"/>\n"
                  "</project>\n";
    fs::path root = fs::path(testing::TempDir()) / "kage-command-check" / name;
    fs::remove_all(root);
    for (const auto& [path, content] : tree) {
        fs::create_directories((root / path).parent_path());
        std::ofstream(root / path, std::ios::binary) << content;
    }
    return fs::canonical(root);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> all;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        all.push_back(line);
    return all;
}

struct Runs {
    kage::test::RunResult validate, play, scene;
};

Runs runAll(const fs::path& root) {
    return {runKage("validate " + (root / "projects/Game/Game.kproject").string()),
            runKage("play " + (root / "projects/Game").string() + " --headless --ticks 1"),
            runKage("validate --project " + (root / "projects/Game").string() + " " +
                    (root / "packages/Game/scenes/Level.kscene").string())};
}

} // namespace

TEST(CommandCheckCli, CommandsThatResolvePassValidateAndPlay) {
    fs::path root =
        writeGame("valid", "Player.Health.Heal 10&#10;# a comment&#10;Player.Health.maxHealth 120");
    Runs r = runAll(root);
    EXPECT_EQ(r.validate.exitCode, 0) << r.validate.err;
    EXPECT_EQ(r.play.exitCode, 0) << r.play.err;
    EXPECT_EQ(r.scene.exitCode, 0) << r.scene.err;
}

TEST(CommandCheckCli, AnUnknownEntityAndAMisspeltCommandAreRefusedByBoth) {
    fs::path root = writeGame("nobody", "Nobody.Health.Heel 10");
    Runs r = runAll(root);
    EXPECT_EQ(r.validate.exitCode, 1) << r.validate.err;
    EXPECT_EQ(r.play.exitCode, 1) << r.play.out << r.play.err;
    EXPECT_EQ(r.scene.exitCode, 1) << r.scene.err;
    std::vector<std::string> validate = lines(r.validate.err), play = lines(r.play.err);
    ASSERT_GE(validate.size(), 2u) << r.validate.err;
    ASSERT_FALSE(play.empty());
    EXPECT_TRUE(std::regex_match(play.front(), kLocatedError)) << play.front();
    EXPECT_EQ(validate.front(), play.front());
    std::string scene = (root / "packages/Game/scenes/Level.kscene").string();
    EXPECT_EQ(validate[0],
              scene + ":8:49: error: `Porch.Trigger.onLeave`: unknown entity `Nobody`");
    EXPECT_EQ(validate[1], scene + ":8:63: error: `Porch.Trigger.onLeave`: component type "
                                   "`Health` has no property or command `Heel` — did you mean "
                                   "`Heal`?");
    // The scene checked on its own gives the same errors.
    EXPECT_NE(r.scene.err.find(validate[0] + "\n" + validate[1]), std::string::npos) << r.scene.err;
}

TEST(CommandCheckCli, ABadLineOfATemplateValueIsLocatedInTheTemplate) {
    fs::path root = writeGame("template", "Player.Health.Heal 1",
                              "Player.Health.Heal 1&#10;Player.Helth.Heal 2");
    Runs r = runAll(root);
    EXPECT_EQ(r.validate.exitCode, 1) << r.validate.err;
    EXPECT_EQ(r.play.exitCode, 1) << r.play.err;
    std::string first = lines(r.validate.err).at(0);
    EXPECT_EQ(lines(r.play.err).at(0), first);
    // Line 5 of the template; the value starts at column 41, `&#10;` takes 5 columns.
    EXPECT_EQ(first, (root / "packages/Game/templates/Porch.ktemplate").string() +
                         ":5:" + std::to_string(41 + 20 + 5 + 7) +
                         ": error: `Porch.Trigger.onEnter` (from template `Game/Porch`), line 2: "
                         "entity `Player` has no component `Helth` — did you mean `Health`?");
}
