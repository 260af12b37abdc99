// gameplay::InputMap: the shipped default map, the binding semantics, and every error located.

#include "InputTree.h"

#include "runtime/gameplay/InputMap.h"
#include "runtime/gameplay/Keys.h"
#include "runtime/io/Project.h"

#include <gtest/gtest.h>

using namespace kage;

namespace {

const std::string kSource = KAGE_SOURCE_DIR;

std::optional<gameplay::InputMap> load(const std::string& body, core::Diagnostics& d) {
    return gameplay::loadInputMapText(test::kXmlHeader + body, "map.kinputmap", d);
}

/** The first diagnostic, or "" (the tests compare whole located messages). */
std::string first(const core::Diagnostics& d) {
    return d.items().empty() ? "" : d.items().front().toString();
}

std::vector<std::string> bindingNames(const gameplay::InputAction& action) {
    std::vector<std::string> names;
    for (const gameplay::InputBinding& b : action.bindings)
        names.push_back(b.name);
    return names;
}

} // namespace

TEST(InputMap, TheDefaultMapBindsTheDocumentedControls) {
    core::Diagnostics d;
    auto map = gameplay::loadInputMap(kSource + "/packages/Base/input/default.kinputmap", d);
    ASSERT_TRUE(map) << d.toString();
    EXPECT_EQ(map->actionNames(),
              (std::vector<std::string>{"MoveForward", "MoveBack", "MoveLeft", "MoveRight", "Run",
                                        "Sneak", "Crouch", "Jump", "Attack", "Secondary", "Use"}));
    using V = std::vector<std::string>;
    EXPECT_EQ(bindingNames(*map->find("MoveForward")), (V{"W", "Up"}));
    EXPECT_EQ(bindingNames(*map->find("MoveBack")), (V{"S", "Down"}));
    EXPECT_EQ(bindingNames(*map->find("MoveLeft")), (V{"A", "Left"}));
    EXPECT_EQ(bindingNames(*map->find("MoveRight")), (V{"D", "Right"}));
    EXPECT_EQ(bindingNames(*map->find("Run")), (V{"LeftShift", "RightShift"}));
    EXPECT_EQ(bindingNames(*map->find("Sneak")), (V{"LeftControl", "RightControl"}));
    EXPECT_EQ(bindingNames(*map->find("Crouch")), (V{"C"}));
    EXPECT_EQ(bindingNames(*map->find("Jump")), (V{"Space"}));
    EXPECT_EQ(bindingNames(*map->find("Attack")), (V{"left"}));
    EXPECT_EQ(bindingNames(*map->find("Secondary")), (V{"right"}));
    EXPECT_EQ(bindingNames(*map->find("Use")), (V{"E"}));
    EXPECT_EQ(map->find("Attack")->bindings[0].device, gameplay::InputBinding::Device::MouseButton);
    EXPECT_EQ(map->find("Attack")->bindings[0].code, 0);
    EXPECT_EQ(map->find("MoveForward")->bindings[0].code, 87); // GLFW_KEY_W
    EXPECT_EQ(map->find("Run")->bindings[0].code, 340);        // GLFW_KEY_LEFT_SHIFT
    EXPECT_TRUE(map->look.enabled);
    EXPECT_FLOAT_EQ(map->look.sensitivity, 0.15f);
    for (const gameplay::InputAction& action : map->actions)
        EXPECT_FALSE(action.doc.empty()) << action.name << " is documented";
}

TEST(InputMap, KeyNamesAreGlfwTokensInPascalCase) {
    EXPECT_EQ(gameplay::keyCode("LeftShift"), 340);
    EXPECT_EQ(gameplay::keyCode("Kp0"), 320);
    EXPECT_EQ(gameplay::keyCode("F12"), 301);
    EXPECT_EQ(gameplay::keyCode("GraveAccent"), 96);
    EXPECT_EQ(gameplay::keyCode("leftshift"), std::nullopt);
    EXPECT_EQ(gameplay::mouseButtonCode("middle"), 2);
    EXPECT_EQ(gameplay::mouseButtonCode("button8"), 7);
}

TEST(InputMap, ValuesSumHeldBindingsClampedToOne) {
    core::Diagnostics d;
    auto map = gameplay::loadInputMapText(test::testInputMap(), "test.kinputmap", d);
    ASSERT_TRUE(map) << d.toString();
    auto heldOf = [](std::set<std::string> names) {
        return [names](const gameplay::InputBinding& b) { return names.count(b.name) > 0; };
    };
    const gameplay::InputAction& forward = *map->find("MoveForward");
    const gameplay::InputAction& strafe = *map->find("Strafe");
    EXPECT_EQ(gameplay::InputMap::value(forward, heldOf({})), 0.0f);
    EXPECT_EQ(gameplay::InputMap::value(forward, heldOf({"W"})), 1.0f);
    EXPECT_EQ(gameplay::InputMap::value(forward, heldOf({"W", "Up"})), 1.0f); // clamped
    EXPECT_EQ(gameplay::InputMap::value(strafe, heldOf({"A"})), -1.0f);
    EXPECT_EQ(gameplay::InputMap::value(strafe, heldOf({"A", "D"})), 0.0f); // an axis cancels
    EXPECT_EQ(map->find("Hurt")->command, "Dummy.Health.TakeDamage 10");
    EXPECT_EQ(map->find("Hurt")->commandWhere.line, 6);
    EXPECT_EQ(map->find("Hurt")->commandWhere.column, 25);
}

TEST(InputMap, AnUnknownKeyIsLocatedWithTheClosestName) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<inputmap name=\"M\">\n"
                      "    <action name=\"Run\">\n"
                      "        <key name=\"LeftShfit\"/>\n"
                      "    </action>\n"
                      "</inputmap>\n",
                      d));
    EXPECT_EQ(first(d),
              "map.kinputmap:4:14: error: unknown key `LeftShfit` — did you mean `LeftShift`?");
}

TEST(InputMap, AnUnknownMouseButtonIsLocatedWithTheClosestName) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<inputmap name=\"M\">\n"
                      "    <action name=\"Attack\"><mouse button=\"lefft\"/></action>\n"
                      "</inputmap>\n",
                      d));
    EXPECT_EQ(first(d),
              "map.kinputmap:3:34: error: unknown mouse button `lefft` — did you mean `left`?");
}

TEST(InputMap, DuplicatesAreLocated) {
    core::Diagnostics d;
    EXPECT_FALSE(
        load("<inputmap name=\"M\">\n"
             "    <action name=\"Jump\"><key name=\"Space\"/><key name=\"Space\"/></action>\n"
             "    <action name=\"Jump\"/>\n"
             "    <look mouse=\"true\"/>\n"
             "    <look mouse=\"false\"/>\n"
             "</inputmap>\n",
             d));
    ASSERT_EQ(d.errorCount(), 3) << d.toString();
    EXPECT_EQ(d.items()[0].toString(), "map.kinputmap:3:49: error: `Space` is bound twice to "
                                       "`Jump` (first at map.kinputmap:3:30)");
    EXPECT_EQ(d.items()[1].toString(), "map.kinputmap:4:13: error: action `Jump` is already "
                                       "defined at map.kinputmap:3:5");
    EXPECT_EQ(d.items()[2].toString(),
              "map.kinputmap:6:5: error: <look> is given twice (first at line 5)");
}

TEST(InputMap, SchemaViolationsAreLocated) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<inputmap name=\"M\">\n"
                      "    <action name=\"Run\"><key name=\"W\" value=\"2\"/></action>\n"
                      "</inputmap>\n",
                      d));
    EXPECT_EQ(first(d).rfind("map.kinputmap:3:38: error: ", 0), 0u) << first(d);
    EXPECT_NE(first(d).find("'value'"), std::string::npos) << first(d);

    core::Diagnostics missing;
    EXPECT_FALSE(
        load("<inputmap name=\"M\">\n    <action doc=\"no name\"/>\n</inputmap>\n", missing));
    EXPECT_EQ(first(missing).rfind("map.kinputmap:3:5: error: ", 0), 0u) << first(missing);
}

TEST(InputMap, MalformedXmlIsLocated) {
    core::Diagnostics d;
    EXPECT_FALSE(load("<inputmap name=\"M\">\n    <action name=\"Run\"\n</inputmap>\n", d));
    EXPECT_EQ(first(d).rfind("map.kinputmap:3:", 0), 0u) << first(d);
    EXPECT_NE(first(d).find(": error: "), std::string::npos);
}

TEST(InputMap, TheProjectSettingNamesTheMapAndAMissingOneIsLocatedAtTheSetting) {
    test::Tree changes = {{"packages/Game/input/test.kinputmap", ""}};
    auto root = test::writeTree("missing-map", test::inputTestTree(), changes);
    core::Diagnostics d;
    auto project = io::loadProject((root / "projects/Game/Game.kproject").string(), d);
    ASSERT_TRUE(project) << d.toString();
    EXPECT_FALSE(gameplay::loadProjectInputMap(*project, project->fileSystem(), d));
    ASSERT_EQ(d.errorCount(), 1);
    EXPECT_EQ(d.items()[0].location.line, 5);
    EXPECT_EQ(d.items()[0].location.column, 30);
    EXPECT_NE(d.items()[0].message.find("input map `Game/input/test.kinputmap`"), std::string::npos)
        << d.toString();

    auto good = test::writeTree("good-map", test::inputTestTree());
    core::Diagnostics ok;
    auto goodProject = io::loadProject((good / "projects/Game/Game.kproject").string(), ok);
    ASSERT_TRUE(goodProject) << ok.toString();
    auto map = gameplay::loadProjectInputMap(*goodProject, goodProject->fileSystem(), ok);
    ASSERT_TRUE(map) << ok.toString();
    EXPECT_EQ(map->name, "Test");
}

TEST(InputMap, WithoutASettingAProjectUsesBasesMapOrNone) {
    // The test tree lists no Base: no setting means the empty map.
    std::string project = test::kXmlHeader +
                          "<project name=\"Game\" startScene=\"Game/scenes/Level.kscene\">\n"
                          "    <package name=\"Common\"/>\n"
                          "    <package name=\"Game\"/>\n"
                          "</project>\n";
    auto root = test::writeTree("no-setting", test::inputTestTree(),
                                {{"projects/Game/Game.kproject", project}});
    core::Diagnostics d;
    auto loaded = io::loadProject((root / "projects/Game/Game.kproject").string(), d);
    ASSERT_TRUE(loaded) << d.toString();
    auto map = gameplay::loadProjectInputMap(*loaded, loaded->fileSystem(), d);
    ASSERT_TRUE(map) << d.toString();
    EXPECT_TRUE(map->actions.empty());

    // The shipped project uses Base and names no map: Base's default.
    auto shipped = io::loadProject(kSource + "/projects/SilenceOfNight/SilenceOfNight.kproject", d);
    ASSERT_TRUE(shipped) << d.toString();
    auto base = gameplay::loadProjectInputMap(*shipped, shipped->fileSystem(), d);
    ASSERT_TRUE(base) << d.toString();
    EXPECT_EQ(base->name, "Default");
}
