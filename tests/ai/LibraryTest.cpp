// The built-in senses and states: complete, documented, and reading the world through its
// interfaces.
#include "AiTestSupport.h"
#include "runtime/ai/AgentBrain.h"

#include <gtest/gtest.h>

using namespace kage::ai;
using namespace kage::ai::test;

TEST(Library, HoldsEverySenseAndStateOfTheChapterWithDocs) {
    const Library& library = Library::builtin();
    for (const char* sense : {"SensePlayerDead",        "SenseSeePlayer",    "SenseHearPlayer",
                              "SenseFellowAgents",      "SensePlayerNear",   "SensePlayerFar",
                              "SenseTimedAlertTooLong", "SenseAgentAstray",  "SenseAgentLowHealth",
                              "SenseAgentZeroHealth",   "SensePlayerIdle",   "SenseAgentThreatened",
                              "SenseObstacle",          "SenseAttackDone",   "SenseSecAttacked",
                              "SensePriAttacked",       "SensePounced",      "SenseFaintTooLong",
                              "SensePlayerFacingAgent", "SenseInPlayerRange"}) {
        int index = library.senseIndex(sense);
        ASSERT_GE(index, 0) << sense;
        EXPECT_FALSE(library.sense(index).doc.empty()) << sense;
        EXPECT_FALSE(library.sense(index).reads.empty()) << sense;
        EXPECT_TRUE(library.sense(index).check) << sense;
    }
    for (const char* state :
         {"StateIdle", "StatePatrol", "StateTimedAlert", "StateAlert", "StateHunt", "StateFight",
          "StateFlee", "StateAttack", "StateBlock", "StateRecoil", "StateFaint", "StateDead",
          "StateGotCut", "StateGlobal"}) {
        int index = library.stateIndex(state);
        ASSERT_GE(index, 0) << state;
        EXPECT_FALSE(library.state(index).doc.empty()) << state;
    }
}

namespace {

struct FakeBody : AgentBody {
    glm::vec3 at{0, 0, 0};
    glm::vec3 facing{0, 0, 1};
    float hp = 100;
    bool stance = false;
    int stops = 0;
    glm::vec3 position() const override { return at; }
    glm::vec3 forward() const override { return facing; }
    glm::vec3 homePosition() const override { return {0, 0, 0}; }
    float health() const override { return hp; }
    void setFightStance(bool on) override { stance = on; }
    void stopAnimations() override { ++stops; }
};

struct FakePlayer : PlayerView {
    glm::vec3 at{0, 0, 5};
    glm::vec3 facing{0, 0, -1};
    bool attacking = false;
    glm::vec3 position() const override { return at; }
    glm::vec3 forward() const override { return facing; }
    bool dead() const override { return false; }
    bool idle() const override { return !attacking; }
    bool primaryAttacking() const override { return attacking; }
    bool secondaryAttacking() const override { return false; }
    bool pouncing(const glm::vec3&) const override { return false; }
};

struct FakeServices : GameServices {
    std::vector<std::string> log;
    VocalLine chooseVocal(std::string_view category) override {
        return {"vocal", "Who goes there? (" + std::string(category) + ")"};
    }
    void showSubtitle(std::string_view text) override {
        log.push_back("subtitle " + std::string(text));
    }
    void requestMusicLayer(std::string_view layer, bool on) override {
        log.push_back("music " + std::string(layer) + (on ? " on" : " off"));
    }
    void countAlertedAgent() override { log.push_back("score alerted"); }
};

std::shared_ptr<const TableSet> compile(const TableFolder& folder, const std::string& body) {
    kage::core::Diagnostics diagnostics;
    TableCatalog catalog;
    auto tables =
        TableSet::compile(folder.write("t.ssmap", ssmap("defaults=\"StatePatrol\"", body)), catalog,
                          Library::builtin(), diagnostics);
    EXPECT_TRUE(tables) << diagnostics.toString();
    return tables ? std::make_shared<const TableSet>(std::move(*tables)) : nullptr;
}

} // namespace

TEST(Library, SeePlayerUsesRadiusAngleAndLoseSightRadius) {
    TableFolder folder;
    auto tables = compile(
        folder, "<state name=\"StatePatrol\"><pair sense=\"SenseSeePlayer\" react=\"StateAlert\"/>"
                "</state><state name=\"StateAlert\"><pair sense=\"not_SenseSeePlayer\" "
                "react=\"StatePatrol\"/></state>");
    ASSERT_TRUE(tables);
    FakeBody body;
    FakePlayer player;
    AgentBrain brain(tables, Library::builtin().stateIndex("StatePatrol"));
    brain.context().body = &body;
    brain.context().player = &player;
    brain.properties().sightRadius = 10;
    brain.properties().loseSightRadius = 20;
    brain.start();
    player.at = {0, 0, -5}; // behind the agent
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StatePatrol");
    player.at = {0, 0, 15}; // ahead but beyond sight
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StatePatrol");
    player.at = {0, 0, 8};
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StateAlert");
    player.at = {0, 0, 15}; // seen already: kept up to the lose-sight radius
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StateAlert");
    player.at = {0, 0, 25};
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StatePatrol");
}

TEST(Library, PriAttackedIsBuiltFromFacingAndRange) {
    TableFolder folder;
    auto tables = compile(
        folder,
        "<state name=\"StatePatrol\"/><state name=\"StateRecoil\"/>"
        "<state name=\"StateGlobal\"><pair sense=\"SensePriAttacked\" react=\"StateRecoil\"/>"
        "</state>");
    ASSERT_TRUE(tables);
    FakeBody body;
    FakePlayer player;
    AgentBrain brain(tables, Library::builtin().stateIndex("StatePatrol"));
    brain.context().body = &body;
    brain.context().player = &player;
    brain.start();
    player.attacking = true;
    player.at = {0, 0, 5}; // facing the agent but out of range
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StatePatrol");
    player.at = {0, 0, 1.5f};
    player.facing = {0, 0, 1}; // in range, turned away
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StatePatrol");
    player.facing = {0, 0, -1};
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StateRecoil");
}

TEST(Library, StateAlertEnterAndExitCarryListing8And10) {
    TableFolder folder;
    auto tables = compile(
        folder, "<state name=\"StatePatrol\"><pair sense=\"SenseHearPlayer\" react=\"StateAlert\"/>"
                "</state><state name=\"StateAlert\"><pair sense=\"Default\" react=\"StatePatrol\"/>"
                "</state>");
    ASSERT_TRUE(tables);
    struct Noise : Perception {
        float lightLevel(const glm::vec3&) const override { return 1; }
        bool lineOfSight(const glm::vec3&, const glm::vec3&) const override { return true; }
        float playerNoiseAt(const glm::vec3&) const override { return 0.9f; }
    } noise;
    FakeBody body;
    FakeServices services;
    AgentBrain brain(tables, Library::builtin().stateIndex("StatePatrol"));
    brain.context().body = &body;
    brain.context().perception = &noise;
    brain.context().services = &services;
    brain.start();
    brain.think(0.1);
    ASSERT_EQ(brain.currentStateName(), "StateAlert");
    EXPECT_TRUE(body.stance);
    EXPECT_EQ(services.log, (std::vector<std::string>{"subtitle Who goes there? (alert)",
                                                      "music tension on", "score alerted"}));
    EXPECT_EQ(brain.lastFiredSense(), "SenseHearPlayer");
    brain.think(0.1);
    EXPECT_EQ(brain.currentStateName(), "StatePatrol");
    EXPECT_FALSE(body.stance);
    EXPECT_EQ(services.log.back(), "music tension off");
}

TEST(Library, TimedAlertTooLongCountsTimeInState) {
    TableFolder folder;
    auto tables = compile(
        folder, "<state name=\"StatePatrol\"><pair sense=\"Default\" react=\"StateTimedAlert\"/>"
                "</state><state name=\"StateTimedAlert\"><pair sense=\"SenseTimedAlertTooLong\" "
                "react=\"StateIdle\"/></state><state name=\"StateIdle\"/>");
    ASSERT_TRUE(tables);
    AgentBrain brain(tables, Library::builtin().stateIndex("StatePatrol"));
    brain.properties().timedAlertDuration = 1.0f;
    brain.start();
    brain.think(0.5); // → TimedAlert (time in state restarts)
    for (int i = 0; i < 3; ++i)
        brain.think(0.25);
    EXPECT_EQ(brain.currentStateName(), "StateTimedAlert");
    brain.think(0.25);
    EXPECT_EQ(brain.currentStateName(), "StateIdle");
}
