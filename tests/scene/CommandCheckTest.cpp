// Command lines checked before play (issue 14 item 3, issue 16 item 1): scene::checkCommands
// resolves a line against the entities a scene will contain without running it, with the
// Console's own resolver, and checkScene reports every bad line of a command-valued property at
// its file:line:col.

#include "TestWorld.h"

#include "runtime/scene/CommandCheck.h"
#include "runtime/scene/Console.h"
#include "runtime/scene/Scene.h"

#include <filesystem>
#include <fstream>

using namespace kage;
namespace fs = std::filesystem;

namespace {

const char* kLevel = R"(<scene name="Level">
    <primary>
        <entity name="priScore" template="P/Keeper"/>
    </primary>
    <entities>
        <entity name="Player" template="P/Hero"/>
        <entity name="Enemy12" template="P/Hero">
            <component name="Lamp" type="Light"/>
        </entity>
        <entity name="Porch" template="P/Box"/>
    </entities>
</scene>)";

/** Templates and a scene: Player and Enemy12 (Health, Transform, Light; Enemy12 adds a Light
 *  named Lamp), Porch (a trigger volume `Trigger`) and the primary priScore. */
struct CommandWorld : test::TestWorld {
    std::optional<scene::SceneDescription> scene;
    CommandWorld(const std::string& sceneXml = kLevel) {
        addTemplate("P", R"(<template name="Hero"><component name="Health" type="Health"/>
            <component name="Transform" type="Transform"/><component name="Light" type="Light"/></template>)");
        addTemplate("P", R"(<template name="Box">
<component name="Transform" type="Transform"/>
<component name="Trigger" type="TriggerVolume">
<property name="onLeave" value="Player.Health.Heal 5"/>
</component>
</template>)");
        addTemplate("P",
                    R"(<template name="Keeper"><component name="Score" type="Score"/></template>)");
        core::Diagnostics d;
        auto document = io::parseXml(sceneXml, "Level.kscene", d);
        EXPECT_TRUE(document) << d.toString();
        if (document) scene = scene::sceneFromXml(*document, d);
        EXPECT_TRUE(scene) << d.toString();
    }

    std::vector<scene::CommandProblem> check(std::string_view text) const {
        scene::SceneCommandTargets targets(*scene, templates);
        return scene::checkCommands(text, targets, registries.propertyTypes,
                                    &registries.componentTypes);
    }

    /** The one problem of a line (fails the test when there is not exactly one). */
    scene::CommandProblem problem(std::string_view line) const {
        auto problems = check(line);
        EXPECT_EQ(problems.size(), 1u) << line;
        return problems.empty() ? scene::CommandProblem{} : problems.front();
    }

    core::Diagnostics checkScene() const {
        core::Diagnostics d;
        scene::checkScene(*scene, templates, nullptr, d);
        return d;
    }
};

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST(CommandCheck, AValidScriptPasses) {
    CommandWorld w;
    EXPECT_TRUE(w.check("Player.Health.Heal 10\n"
                        "# a comment line\n"
                        "\n"
                        "  Enemy12.Health.TakeDamage 2.5   # trailing comment\n"
                        "Enemy12.Lamp.type box\n"
                        "Player.Transform.position (1, 2, 3)\n"
                        "Player.Transform.position 4 5 6\n"
                        "priScore.Score.target \"the gate\"\n"
                        "Porch.Trigger.once true\n"
                        "Player.Health.maxHealth")
                    .empty());
}

TEST(CommandCheck, AnUnknownEntityIsNamedWithItsColumnAndADidYouMean) {
    CommandWorld w;
    scene::CommandProblem p = w.problem("Playr.Health.Heal 10");
    EXPECT_EQ(p.line, 1);
    EXPECT_EQ(p.column, 1);
    EXPECT_TRUE(contains(p.message, "unknown entity `Playr` — did you mean `Player`?"))
        << p.message;
    // Primary entities are part of the scene too.
    p = w.problem("  priScor.Score.target x");
    EXPECT_EQ(p.column, 3);
    EXPECT_TRUE(contains(p.message, "did you mean `priScore`")) << p.message;
}

TEST(CommandCheck, AnUnknownComponentIsNamedWithItsColumnAndADidYouMean) {
    CommandWorld w;
    scene::CommandProblem p = w.problem("Player.Helth.Heal 10");
    EXPECT_EQ(p.column, 8);
    EXPECT_TRUE(contains(p.message, "entity `Player` has no component `Helth` — did you mean "
                                    "`Health`?"))
        << p.message;
    // A component the scene entity adds is known on that entity only.
    EXPECT_TRUE(w.check("Enemy12.Lamp.range 3").empty());
    p = w.problem("Player.Lamp.range 3");
    EXPECT_EQ(p.column, 8);
    EXPECT_TRUE(contains(p.message, "has no component `Lamp`")) << p.message;
}

TEST(CommandCheck, AnUnknownPropertyOrCommandIsNamedWithItsColumnAndADidYouMean) {
    CommandWorld w;
    scene::CommandProblem p = w.problem("Player.Health.maxHelth 5");
    EXPECT_EQ(p.column, 15);
    EXPECT_TRUE(contains(p.message, "did you mean `maxHealth`")) << p.message;
    p = w.problem("Player.Health.Heel 10");
    EXPECT_EQ(p.column, 15);
    EXPECT_TRUE(contains(p.message, "component type `Health` has no property or command `Heel` — "
                                    "did you mean `Heal`?"))
        << p.message;
}

TEST(CommandCheck, WrongArgumentCountsAreLocated) {
    CommandWorld w;
    scene::CommandProblem p = w.problem("Player.Health.Heal 1 2");
    EXPECT_EQ(p.column, 22);
    EXPECT_TRUE(contains(p.message, "`Heal` takes 1 argument(s)")) << p.message;
    p = w.problem("Player.Health.Heal");
    EXPECT_EQ(p.column, 19); // just after the line
    EXPECT_TRUE(contains(p.message, "`amount` (float) is missing")) << p.message;
}

TEST(CommandCheck, ValuesAreParsedByTheirPropertyType) {
    CommandWorld w;
    scene::CommandProblem p = w.problem("Player.Health.Heal lots");
    EXPECT_EQ(p.column, 20);
    EXPECT_TRUE(contains(p.message, "argument `amount`")) << p.message;
    EXPECT_TRUE(contains(p.message, "not a number")) << p.message;
    p = w.problem("Player.Health.maxHealth -5");
    EXPECT_EQ(p.column, 25);
    EXPECT_TRUE(contains(p.message, "`-5` is outside the range 0 to ")) << p.message;
    p = w.problem("Player.Light.type bxo");
    EXPECT_EQ(p.column, 19);
    EXPECT_TRUE(contains(p.message, "did you mean `box`")) << p.message;
    p = w.problem("Player.Transform.position 1 2 x");
    EXPECT_EQ(p.column, 27);
    p = w.problem("Porch.Trigger.once maybe");
    EXPECT_EQ(p.column, 20);
    p = w.problem("Player.Health.maxHealth \"unterminated");
    EXPECT_EQ(p.column, 25);
    EXPECT_TRUE(contains(p.message, "unterminated string")) << p.message;
    p = w.problem("Player.Health");
    EXPECT_TRUE(contains(p.message, "expected Entity.Component.Property")) << p.message;
}

TEST(CommandCheck, AnUnknownEntityStillHasItsCommandChecked) {
    CommandWorld w;
    auto problems = w.check("Nobody.Health.Heel 10");
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].column, 1);
    EXPECT_TRUE(contains(problems[0].message, "unknown entity `Nobody`")) << problems[0].message;
    EXPECT_EQ(problems[1].column, 15);
    EXPECT_TRUE(contains(problems[1].message, "did you mean `Heal`")) << problems[1].message;
    // A good command on an unknown entity is one problem; a component name that is no type is
    // not guessed at.
    EXPECT_EQ(w.check("Nobody.Health.Heal 10").size(), 1u);
    EXPECT_EQ(w.check("Nobody.Hat.Heel 10").size(), 1u);
}

TEST(CommandCheck, EveryLineOfAScriptIsCheckedWithItsLineNumber) {
    CommandWorld w;
    auto problems =
        w.check("Player.Health.Heal 1\n# fine\nPlayer.Health.Heel 1\nPlayr.Health.Heal 1");
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_EQ(problems[0].line, 3);
    EXPECT_EQ(problems[0].column, 15);
    EXPECT_EQ(problems[0].offset, std::string("Player.Health.Heal 1\n# fine\n").size() + 14);
    EXPECT_EQ(problems[1].line, 4);
    EXPECT_EQ(problems[1].column, 1);
}

// For every line whose failure is not a run-time condition, checking against the scene and
// running against the entities made from it succeed or fail together, with the same error.
TEST(CommandCheck, CheckAndExecuteAgreeOnACorpus) {
    CommandWorld w;
    const std::vector<std::string> corpus = {
        "Player.Health.Heal 10",
        "Player.Health.maxHealth 150",
        "Player.Health.maxHealth",
        "Player.Health.maxHealth -1",
        "Player.Health.maxHealth 1e9",
        "Player.Health.maxHealth lots",
        "Player.Health.maxHealth \"12\"",
        "Player.Health.health 1 2",
        "Player.Health.TakeDamage",
        "Player.Health.TakeDamage 1 2",
        "Player.Health.TakeDamage (1)",
        "Player.Health.Heel 1",
        "Player.Helth.Heal 1",
        "Playr.Health.Heal 1",
        "Nobody.Health.Heel 10",
        "Player.Health",
        "Player..Health.Heal",
        "Player.Health.Heal.",
        "Player",
        "",
        "   # comment",
        "Player.Transform.position (1, 2, 3)",
        "Player.Transform.position 1 2",
        "Player.Transform.position 1 2 3 4",
        "Player.Transform.position (1, 2",
        "Player.Light.type box",
        "Player.Light.type bxo",
        "Player.Light.range -3",
        "Enemy12.Lamp.type box",
        "Player.Lamp.type box",
        "priScore.Score.target \"the gate\"",
        "priScore.Score.alertPenalty 2.5",
        "priScore.Score.target \"open",
        "Porch.Trigger.once yes",
        "Porch.Trigger.once true",
        "Porch.Trigger.filter guards",
        "Porch.Trigger.filter gaurds",
        "Porch.Trigger.extents 1 1 -1",
        "Porch.Transform.position 0 0 0 # here",
    };
    int failures = 0;
    for (const std::string& line : corpus) {
        SCOPED_TRACE(line);
        // A fresh world per line: a run changes values, the check never does.
        scene::EntityManager entities(w.registries, w.templates);
        core::Diagnostics d;
        entities.instantiate(*w.scene, d);
        ASSERT_FALSE(d.hasErrors()) << d.toString();
        auto problems = w.check(line);
        scene::ConsoleResult run = scene::Console(entities).execute(line);
        EXPECT_EQ(run.ok, problems.empty()) << run.error;
        if (!run.ok && !problems.empty()) {
            EXPECT_EQ(run.column, problems.front().column);
            EXPECT_EQ(run.error, problems.front().message);
            ++failures;
        }
        // The Console's own check mode agrees too.
        scene::ConsoleResult live = scene::Console(entities).check(line);
        EXPECT_EQ(live.ok, problems.empty()) << live.error;
    }
    EXPECT_GE(failures, 20); // the corpus exercises failures, not only successes
}

TEST(CommandCheck, TriggerVolumeCommandsAreMarkedAsData) {
    test::TestWorld w;
    const scene::ComponentType* trigger = w.registries.componentTypes.find("TriggerVolume");
    ASSERT_TRUE(trigger);
    std::vector<std::string> marked;
    for (const scene::ComponentType* type : w.registries.componentTypes.all())
        for (const scene::PropertyDesc& p : type->properties)
            if (p.holdsCommands) marked.push_back(type->name + "." + p.name);
    EXPECT_EQ(marked, (std::vector<std::string>{"TriggerVolume.onEnter", "TriggerVolume.onLeave"}));
    // The marker keeps the property a string: the studio shows a text field for it.
    EXPECT_EQ(trigger->property("onEnter")->type, "string");
    scene::Registries r;
    EXPECT_THROW(r.component("Bad", "").property("n", "int", "1", "").holdsCommands().done(),
                 core::Error);
    EXPECT_THROW(r.component("Early", "").holdsCommands(), core::Error);
}

TEST(CommandCheck, CheckSceneLocatesEachBadLineAtItsValue) {
    CommandWorld w(R"(<scene name="Level">
    <entities>
        <entity name="Player" template="P/Hero"/>
        <entity name="Porch" template="P/Box">
            <component name="Trigger">
                <property name="onEnter" value="Player.Health.Heal 10&#10;Player.Health.Heel 1"/>
                <property name="onLeave" value="Nobody.Health.Heel 10"/>
            </component>
        </entity>
    </entities>
</scene>)");
    core::Diagnostics d = w.checkScene();
    ASSERT_EQ(d.errorCount(), 3) << d.toString();
    const auto& items = d.items();
    // `value="` starts at column 42, so the value's first byte is at 49; `&#10;` takes 5 columns.
    EXPECT_EQ(items[0].location.toString(), "Level.kscene:6:" + std::to_string(49 + 21 + 5 + 14));
    EXPECT_EQ(items[0].message, "`Porch.Trigger.onEnter`, line 2: component type `Health` has no "
                                "property or command `Heel` — did you mean `Heal`?");
    EXPECT_EQ(items[1].location.toString(), "Level.kscene:7:49");
    EXPECT_EQ(items[1].message, "`Porch.Trigger.onLeave`: unknown entity `Nobody`");
    EXPECT_EQ(items[2].location.toString(), "Level.kscene:7:63");
}

TEST(CommandCheck, AValueFromATemplateIsLocatedInTheTemplate) {
    // P/Box's onLeave heals Player: a scene without a Player makes it wrong.
    CommandWorld w(R"(<scene name="Level">
    <entities>
        <entity name="Porch" template="P/Box"/>
    </entities>
</scene>)");
    core::Diagnostics d = w.checkScene();
    ASSERT_EQ(d.errorCount(), 1) << d.toString();
    EXPECT_EQ(d.items()[0].location.toString(), "P.ktemplate:4:33");
    EXPECT_EQ(d.items()[0].message,
              "`Porch.Trigger.onLeave` (from template `P/Box`): unknown entity `Player`");
}

TEST(CommandCheck, ALiteralLineBreakInTheFileGivesTheNextLine) {
    // Hand-written files may break the value over lines; the error is on the file's line.
    fs::path file = fs::path(testing::TempDir()) / "kage-command-check-Level.kscene";
    std::string xml = R"(<scene name="Level">
    <entities>
        <entity name="Player" template="P/Hero"/>
        <entity name="Porch" template="P/Box">
            <component name="Trigger">
                <property name="onEnter" value="Player.Health.Heal 1
  Player.Health.Heel &amp; 1"/>
            </component>
        </entity>
    </entities>
</scene>)";
    std::ofstream(file, std::ios::binary) << xml;
    CommandWorld w(R"(<scene name="Empty"/>)");
    core::Diagnostics d;
    auto document = io::parseXml(xml, file.string(), d);
    ASSERT_TRUE(document) << d.toString();
    w.scene = scene::sceneFromXml(*document, d);
    ASSERT_TRUE(w.scene);
    d = w.checkScene();
    ASSERT_EQ(d.errorCount(), 1) << d.toString();
    EXPECT_EQ(d.items()[0].location.line, 7);
    EXPECT_EQ(d.items()[0].location.column, 17);
    // Unsaved (the file says something else): the canonical form is assumed, on the attribute's
    // line.
    std::ofstream(file, std::ios::binary) << "<scene/>";
    d = w.checkScene();
    ASSERT_EQ(d.errorCount(), 1) << d.toString();
    EXPECT_EQ(d.items()[0].location.line, 6);
    EXPECT_EQ(d.items()[0].location.column, 49 + 20 + 5 + 16);
    fs::remove(file);
}

TEST(CommandCheck, LinesOnAnEntityWhoseTemplateDoesNotResolveAreNotJudged) {
    CommandWorld w(R"(<scene name="Level">
    <entities>
        <entity name="Ghost" template="P/Nothing"/>
        <entity name="Porch" template="P/Box">
            <component name="Trigger">
                <property name="onEnter" value="Ghost.Health.Heal 1"/>
                <property name="onLeave" value="Ghost.Health.Heel 1"/>
            </component>
        </entity>
    </entities>
</scene>)");
    core::Diagnostics d = w.checkScene();
    // Only the unknown template: what Ghost holds is not known.
    ASSERT_EQ(d.errorCount(), 1) << d.toString();
    EXPECT_TRUE(contains(d.items()[0].message, "unknown template `P/Nothing`"));
}
