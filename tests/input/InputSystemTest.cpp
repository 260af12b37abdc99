// gameplay::InputSystem inside the engine: scripted events at exactly their ticks, live keys and
// mouse through the map, commands on the press edge, and a broken map refusing the load.

#include "InputTree.h"

#include "runtime/engine/Engine.h"
#include "runtime/gameplay/InputScript.h"
#include "runtime/gameplay/InputSystem.h"
#include "runtime/scene/Entity.h"

#include <gtest/gtest.h>

using namespace kage;

namespace {

class InputSystemTest : public testing::Test {
protected:
    void SetUp() override {
        m_root = test::writeTree("system", test::inputTestTree());
        core::Diagnostics d;
        ASSERT_TRUE(m_engine.loadProject((m_root / "projects/Game").string(), "", d))
            << d.toString();
        ASSERT_NE(m_engine.input(), nullptr);
    }

    gameplay::InputSystem& input() { return *m_engine.input(); }

    void play(const std::string& body) {
        core::Diagnostics d;
        auto script = gameplay::loadInputScriptText(body, "test.kinput", &input().map(),
                                                    m_engine.project().fixedStepRate, d);
        ASSERT_TRUE(script) << d.toString();
        input().setScript(std::move(*script));
    }

    float action(const char* name) const { return m_engine.session().action(name); }
    double health() {
        return m_engine.entities().find("Dummy")->componentOfType("Health")->value<double>(
            "health");
    }

    std::filesystem::path m_root;
    engine::Engine m_engine;
};

} // namespace

TEST_F(InputSystemTest, IsTheFirstSystemOfTheStep) {
    ASSERT_FALSE(m_engine.systems().empty());
    EXPECT_EQ(m_engine.systems().front()->name(), "input");
}

TEST_F(InputSystemTest, ScriptedEventsApplyAtExactlyTheFirstTickAtOrAfterTheirTime) {
    play("<input>\n"
         "    <look t=\"0\" yaw=\"90\"/>\n"
         "    <action t=\"0\" name=\"MoveForward\" value=\"1\"/>\n"
         "    <action t=\"0.5\" name=\"Sneak\" value=\"1\"/>\n"
         "    <action t=\"0.51\" name=\"Strafe\" value=\"-0.5\"/>\n"
         "    <look t=\"1\" pitch=\"-20\"/>\n"
         "    <action t=\"4\" name=\"MoveForward\" value=\"0\"/>\n"
         "</input>\n");
    for (long long tick = 0; tick < 250; ++tick) {
        m_engine.step(); // runs tick `tick` (60 Hz: time tick / 60)
        SCOPED_TRACE("tick " + std::to_string(tick));
        EXPECT_EQ(action("MoveForward"), tick < 240 ? 1.0f : 0.0f);
        EXPECT_EQ(action("Sneak"), tick < 30 ? 0.0f : 1.0f);
        EXPECT_EQ(action("Strafe"), tick < 31 ? 0.0f : -0.5f);
        EXPECT_EQ(m_engine.session().lookYaw, 90.0f);
        EXPECT_EQ(m_engine.session().lookPitch, tick < 60 ? 0.0f : -20.0f);
    }
    // Every action of the map is in the session, the untouched ones at 0.
    EXPECT_EQ(m_engine.session().actions.size(), input().map().actions.size());
    EXPECT_EQ(m_engine.session().actions.count("Hurt"), 1u);
}

TEST_F(InputSystemTest, EventsOfOneTickApplyInFileOrder) {
    play("<input>\n"
         "    <action t=\"0.1\" name=\"Sneak\" value=\"1\"/>\n"
         "    <action t=\"0.1\" name=\"Sneak\" value=\"0\"/>\n"
         "    <action t=\"0.1\" name=\"Sneak\" value=\"0.25\"/>\n"
         "</input>\n");
    for (int i = 0; i < 7; ++i)
        m_engine.step();
    EXPECT_EQ(action("Sneak"), 0.25f);
}

TEST_F(InputSystemTest, LiveKeysGoThroughTheMap) {
    input().setKey(87, true); // W
    input().setKey(65, true); // A: Strafe −1
    m_engine.step();
    EXPECT_EQ(action("MoveForward"), 1.0f);
    EXPECT_EQ(action("Strafe"), -1.0f);
    input().setKey(68, true);  // D too: the axis cancels
    input().setKey(265, true); // Up besides W: still 1
    m_engine.step();
    EXPECT_EQ(action("Strafe"), 0.0f);
    EXPECT_EQ(action("MoveForward"), 1.0f);
    input().setKey(87, false);
    input().setKey(265, false);
    input().setKey(341, true); // LeftControl
    m_engine.step();
    EXPECT_EQ(action("MoveForward"), 0.0f);
    EXPECT_EQ(action("Sneak"), 1.0f);
    input().releaseAll();
    m_engine.step();
    EXPECT_EQ(action("Sneak"), 0.0f);
    EXPECT_EQ(action("Strafe"), 0.0f);
}

TEST_F(InputSystemTest, MouseMotionTurnsTheLookBySensitivity) {
    input().addMouseMotion(20, 0); // 0.5 degrees per pixel
    input().addMouseMotion(40, -10);
    m_engine.step();
    EXPECT_EQ(m_engine.session().lookYaw, 30.0f);
    EXPECT_EQ(m_engine.session().lookPitch, 5.0f); // mouse up looks up
    m_engine.step();                               // motion is used once
    EXPECT_EQ(m_engine.session().lookYaw, 30.0f);
    input().addMouseMotion(-100, -1000);
    m_engine.step();
    EXPECT_EQ(m_engine.session().lookYaw, 340.0f);  // kept in [0, 360)
    EXPECT_EQ(m_engine.session().lookPitch, 89.0f); // clamped
}

TEST_F(InputSystemTest, AScriptIgnoresLiveInput) {
    play("<input><action t=\"0\" name=\"Sneak\" value=\"1\"/></input>");
    input().setKey(87, true);
    input().addMouseMotion(100, 0);
    m_engine.step();
    EXPECT_EQ(action("Sneak"), 1.0f);
    EXPECT_EQ(action("MoveForward"), 0.0f);
    EXPECT_EQ(m_engine.session().lookYaw, 0.0f);
}

TEST_F(InputSystemTest, ACommandRunsOnThePressEdgeOnly) {
    EXPECT_EQ(health(), 100);
    input().setKey(72, true); // H: Hurt, TakeDamage 10
    for (int i = 0; i < 5; ++i)
        m_engine.step(); // held for five ticks: one press
    EXPECT_EQ(health(), 90);
    input().setMouseButton(0, true); // a second binding of the held action: no new press
    m_engine.step();
    EXPECT_EQ(health(), 90);
    input().releaseAll();
    m_engine.step();
    EXPECT_EQ(health(), 90);
    input().setMouseButton(0, true);
    m_engine.step();
    EXPECT_EQ(health(), 80);
    EXPECT_TRUE(m_engine.session().runtimeErrors.empty());
}

TEST_F(InputSystemTest, ScriptedPressesRunCommandsAtTheirTicks) {
    play("<input>\n"
         "    <action t=\"0.5\" name=\"Hurt\" value=\"1\"/>\n"
         "    <action t=\"0.6\" name=\"Hurt\" value=\"0.4\"/>\n" // below a half: released
         "    <action t=\"0.7\" name=\"Hurt\" value=\"-1\"/>\n"  // an axis's other side: down
         "</input>\n");
    for (int i = 0; i < 30; ++i)
        m_engine.step();
    EXPECT_EQ(health(), 100); // ticks 0..29
    m_engine.step();
    EXPECT_EQ(health(), 90); // tick 30
    for (int i = 31; i < 42; ++i)
        m_engine.step();
    EXPECT_EQ(health(), 90); // up to tick 41
    m_engine.step();
    EXPECT_EQ(health(), 80); // tick 42
}

TEST_F(InputSystemTest, AFailingCommandIsLoggedWithTheMapsLocationAndPlayGoesOn) {
    input().setKey(70, true); // F: Fail, `Nobody.Health.TakeDamage 1`
    m_engine.step();
    m_engine.step();
    ASSERT_EQ(m_engine.session().runtimeErrors.size(), 1u); // once: on the press
    const std::string& error = m_engine.session().runtimeErrors.front();
    std::string map = (m_root / "packages/Game/input/test.kinputmap").string();
    EXPECT_EQ(error.rfind(map + ":7:25: error: input action `Fail`: command "
                                "`Nobody.Health.TakeDamage 1` failed at tick 0: unknown entity "
                                "`Nobody`",
                          0),
              0u)
        << error;
    EXPECT_EQ(m_engine.ticks(), 2);
}

TEST(InputSystemLoad, ABrokenMapRefusesTheLoadWithItsLocatedError) {
    std::string broken = test::kXmlHeader +
                         "<inputmap name=\"Broken\">\n"
                         "    <action name=\"Run\"><key name=\"Shfit\"/></action>\n"
                         "</inputmap>\n";
    auto root = test::writeTree("broken-map", test::inputTestTree(),
                                {{"packages/Game/input/test.kinputmap", broken}});
    engine::Engine engine;
    core::Diagnostics d;
    EXPECT_FALSE(engine.loadProject((root / "projects/Game").string(), "", d));
    ASSERT_TRUE(d.hasErrors());
    std::string expected = (root / "packages/Game/input/test.kinputmap").string() +
                           ":3:29: error: unknown key `Shfit`";
    EXPECT_EQ(d.items().front().toString().rfind(expected, 0), 0u) << d.toString();
    // validate checks a project the same way (engine::checkProject).
    core::Diagnostics check;
    EXPECT_FALSE(engine::checkProject((root / "projects/Game").string(), "", check));
}
