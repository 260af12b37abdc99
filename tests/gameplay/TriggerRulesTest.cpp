// TriggerRules: filters, `once`, the event log, commands (and their located runtime errors),
// footstep surfaces and floorboard noise, fed enter/leave events by hand.

#include "tests/gameplay/GameplayWorld.h"

#include "runtime/core/Log.h"
#include "runtime/gameplay/Events.h"
#include "runtime/gameplay/Footsteps.h"
#include "runtime/gameplay/TriggerRules.h"

#include <memory>

using namespace kage;
using kage::test::entityXml;

namespace {

struct TriggerWorld : test::GameplayWorld {
    gameplay::TriggerRules rules{session};

    void enter(const std::string& volume, const std::string& who) {
        scene::WorldContext world = context();
        rules.enter(world, entity(volume), entity(who));
    }
    void leave(const std::string& volume, const std::string& who) {
        scene::WorldContext world = context();
        rules.leave(world, entity(volume), entity(who));
    }
    double health(const std::string& who) {
        return entity(who).component("Health")->value<double>("health");
    }
};

std::string records(const gameplay::Session& session) {
    std::string text;
    for (const auto& r : session.triggerLog)
        text += std::to_string(r.tick) + " " + r.trigger + " " + r.event + " " + r.entity + "\n";
    return text;
}

} // namespace

TEST(TriggerRules, OnceFiresTheFirstEntryAndItsLeaveOnly) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero", {{"Health.health", "50"}}) +
           entityXml("Gate", "Box",
                     {{"Trigger.once", "true"},
                      {"Trigger.onEnter", "Player.Health.Heal 10"},
                      {"Trigger.onLeave", "Player.Health.TakeDamage 1"}}));
    for (int i = 0; i < 3; ++i) {
        w.tick = 10 * i;
        w.enter("Gate", "Player");
        w.tick = 10 * i + 5;
        w.leave("Gate", "Player");
    }
    EXPECT_EQ(records(w.session), "0 Gate enter Player\n5 Gate leave Player\n");
    EXPECT_DOUBLE_EQ(w.health("Player"), 59); // one heal, one hurt
    EXPECT_TRUE(w.session.runtimeErrors.empty());
}

TEST(TriggerRules, OncesLeaveIsTheLeaveOfWhoeverFiredIt) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
           entityXml("Gate", "Box", {{"Trigger.once", "true"}, {"Trigger.filter", "any"}}));
    w.enter("Gate", "Player");
    w.enter("Gate", "Guard1");
    w.tick = 4;
    w.leave("Gate", "Guard1");
    w.tick = 6;
    w.leave("Gate", "Player");
    EXPECT_EQ(records(w.session), "0 Gate enter Player\n6 Gate leave Player\n");
}

TEST(TriggerRules, WithoutOnceEveryEntryFires) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero", {{"Health.health", "50"}}) +
           entityXml("Gate", "Box", {{"Trigger.onEnter", "Player.Health.Heal 10"}}));
    for (int i = 0; i < 3; ++i) {
        w.tick = 10 * i;
        w.enter("Gate", "Player");
        w.tick = 10 * i + 5;
        w.leave("Gate", "Player");
    }
    EXPECT_EQ(records(w.session), "0 Gate enter Player\n5 Gate leave Player\n"
                                  "10 Gate enter Player\n15 Gate leave Player\n"
                                  "20 Gate enter Player\n25 Gate leave Player\n");
    EXPECT_DOUBLE_EQ(w.health("Player"), 80);
}

TEST(TriggerRules, FiltersChooseWhoSetsTheVolumeOff) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
           entityXml("Barrel", "Crate", {{"Tags.tags", "heavy wooden"}}) +
           entityXml("Cup", "Crate", {{"Tags.tags", "woodenish"}}) + entityXml("ForPlayer", "Box") +
           entityXml("ForGuards", "Box", {{"Trigger.filter", "guards"}}) +
           entityXml("ForAny", "Box", {{"Trigger.filter", "any"}}) +
           entityXml("ForWood", "Box", {{"Trigger.filter", "tag"}, {"Trigger.tag", "wooden"}}));
    for (const char* who : {"Player", "Guard1", "Barrel", "Cup"})
        for (const char* volume : {"ForPlayer", "ForGuards", "ForAny", "ForWood"})
            w.enter(volume, who);
    EXPECT_EQ(records(w.session), "0 ForPlayer enter Player\n"
                                  "0 ForAny enter Player\n"
                                  "0 ForGuards enter Guard1\n"
                                  "0 ForAny enter Guard1\n"
                                  "0 ForAny enter Barrel\n"
                                  "0 ForWood enter Barrel\n"
                                  "0 ForAny enter Cup\n");
}

TEST(TriggerRules, AGuardDoesNotRunAPlayerTriggersCommands) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero", {{"Health.health", "50"}}) + entityXml("Guard1", "Sentry") +
           entityXml("Gate", "Box",
                     {{"Trigger.once", "true"}, {"Trigger.onEnter", "Player.Health.Heal 10"}}));
    w.enter("Gate", "Guard1");
    w.leave("Gate", "Guard1");
    EXPECT_TRUE(w.session.triggerLog.empty());
    EXPECT_DOUBLE_EQ(w.health("Player"), 50);
    w.enter("Gate", "Player"); // the guard did not use up `once`
    EXPECT_DOUBLE_EQ(w.health("Player"), 60);
}

TEST(TriggerRules, AFailingCommandIsLocatedAndTheOtherLinesStillRun) {
    TriggerWorld w;
    std::vector<std::string> logged;
    auto sink = std::make_shared<core::CallbackSink>(
        [&](const core::LogRecord& r) { logged.push_back(r.channel + ": " + r.message); });
    core::Logger::instance().addSink(sink);
    // The onEnter property is on line 6 of Test.kscene: <scene> 1, <entities><entity Player> 2,
    // its Health 3, </entity> 4, <entity Porch> 5, its Trigger component 6.
    w.load(entityXml("Player", "Hero", {{"Health.health", "50"}}) +
           entityXml("Porch", "Box",
                     {{"Trigger.onEnter",
                       "Nobody.Health.Heal 5&#10;Player.Health.Heal 10&#10;Player.Health.Hop 1"}}));
    w.tick = 7;
    w.enter("Porch", "Player");
    core::Logger::instance().removeSink(sink);

    EXPECT_DOUBLE_EQ(w.health("Player"), 60); // line 2 ran
    ASSERT_EQ(w.session.runtimeErrors.size(), 2u);
    const scene::ValueDecl* where =
        w.scene.find("Porch")->override("Trigger", "onEnter"); // where the parser put it
    ASSERT_NE(where, nullptr);
    std::string location = "Test.kscene:" + std::to_string(where->where.line) + ":" +
                           std::to_string(where->where.column);
    EXPECT_EQ(where->where.line, 6);
    EXPECT_EQ(w.session.runtimeErrors[0],
              location + ": error: trigger `Porch`: onEnter line 1, column 1: unknown entity "
                         "`Nobody`");
    EXPECT_EQ(w.session.runtimeErrors[1].rfind(
                  location + ": error: trigger `Porch`: onEnter line 3, column 15: ", 0),
              0u)
        << w.session.runtimeErrors[1];
    ASSERT_EQ(logged.size(), 2u);
    EXPECT_EQ(logged[0], "gameplay: " + w.session.runtimeErrors[0]);
    EXPECT_EQ(records(w.session), "7 Porch enter Player\n"); // play went on
}

TEST(TriggerRules, TheSurfaceIsTheLastEnteredVolumes) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero") +
           entityXml("Yard", "Box", {{"Trigger.footstepSurface", "gravel"}}) +
           entityXml("Porch", "Box", {{"Trigger.footstepSurface", "wood"}}) +
           entityXml("Hall", "Box"));
    scene::Entity& player = w.entity("Player");
    EXPECT_EQ(w.rules.surfaceOf(player), "none");
    w.enter("Yard", "Player");
    EXPECT_EQ(w.rules.surfaceOf(player), "gravel");
    w.enter("Porch", "Player"); // inside both: the inner one, entered last
    EXPECT_EQ(w.rules.surfaceOf(player), "wood");
    w.enter("Hall", "Player"); // no surface of its own: changes nothing
    EXPECT_EQ(w.rules.surfaceOf(player), "wood");
    w.leave("Porch", "Player");
    EXPECT_EQ(w.rules.surfaceOf(player), "gravel");
    w.leave("Yard", "Player");
    EXPECT_EQ(w.rules.surfaceOf(player), "none");
}

TEST(TriggerRules, AFloorboardCreaksOnEveryEntryWithItsLoudness) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero", {{"Transform.position", "1.5 0 -2"}}) +
           entityXml("Boards", "Box",
                     {{"Trigger.footstepSurface", "floorboard"},
                      {"Trigger.noise", "0.35"},
                      {"Trigger.once", "true"}}));
    w.tick = 3;
    w.enter("Boards", "Player");
    w.leave("Boards", "Player");
    w.moveTo("Player", {2, 0, -2});
    w.tick = 9;
    w.enter("Boards", "Player"); // `once` is about commands: the boards creak again
    ASSERT_EQ(w.session.noiseLog.size(), 2u);
    const gameplay::NoiseEvent& first = w.session.noiseLog[0];
    EXPECT_EQ(first.tick, 3);
    EXPECT_EQ(first.position, glm::vec3(1.5f, 0, -2));
    EXPECT_FLOAT_EQ(first.loudness, 0.35f);
    EXPECT_EQ(first.source, "Player");
    EXPECT_EQ(first.kind, "floorboard");
    EXPECT_EQ(w.session.noiseLog[1].tick, 9);
    EXPECT_EQ(w.session.noiseLog[1].position, glm::vec3(2, 0, -2));
    EXPECT_EQ(w.session.noises.size(), 2u); // nobody cleared this "tick"'s list
    EXPECT_EQ(w.rules.surfaceOf(w.entity("Player")), "floorboard");
}

TEST(TriggerRules, FloorboardsDefaultToLoudness06) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero") +
           entityXml("Boards", "Box", {{"Trigger.footstepSurface", "floorboard"}}));
    w.enter("Boards", "Player");
    ASSERT_EQ(w.session.noiseLog.size(), 1u);
    EXPECT_FLOAT_EQ(w.session.noiseLog[0].loudness, 0.6f);
}

TEST(TriggerRules, AfterTheEndNothingFires) {
    TriggerWorld w;
    w.load(entityXml("Player", "Hero", {{"Health.health", "50"}}) +
           entityXml("Gate", "Box",
                     {{"Trigger.onEnter", "Player.Health.Heal 10"},
                      {"Trigger.footstepSurface", "floorboard"}}));
    int entered = 0;
    auto s = w.entities->events().subscribe<gameplay::VolumeEntered>(
        [&](const gameplay::VolumeEntered&) { ++entered; });
    w.enter("Gate", "Player");
    w.session.ended = "caught";
    w.enter("Gate", "Player");
    EXPECT_EQ(w.session.triggerLog.size(), 1u);
    EXPECT_EQ(w.session.noiseLog.size(), 1u);
    EXPECT_EQ(entered, 1);
    EXPECT_DOUBLE_EQ(w.health("Player"), 60);
}

TEST(Footsteps, LoudnessIsTheGaitsTimesTheSurfacesAtMostOne) {
    using gameplay::Footsteps;
    EXPECT_FLOAT_EQ(Footsteps::loudness("walk", "none"), 0.3f);
    EXPECT_FLOAT_EQ(Footsteps::loudness("walk", "floorboard"), 0.45f);
    EXPECT_FLOAT_EQ(Footsteps::loudness("sneak", "tatami"), 0.05f);
    EXPECT_FLOAT_EQ(Footsteps::loudness("crouch", "grass"), 0.09f);
    EXPECT_FLOAT_EQ(Footsteps::loudness("run", "gravel"), 0.84f);
    EXPECT_FLOAT_EQ(Footsteps::loudness("run", "floorboard"), 0.9f);
    gameplay::Session session;
    session.actions["Run"] = 1;
    EXPECT_EQ(Footsteps::gaitOf(session), "run");
    session.actions["Sneak"] = 1;
    EXPECT_EQ(Footsteps::gaitOf(session), "sneak");
    session.actions["Crouch"] = 1;
    EXPECT_EQ(Footsteps::gaitOf(session), "crouch");
}

TEST(Footsteps, EveryStrideWalkedButNotATeleport) {
    test::GameplayWorld w;
    w.load(entityXml("Player", "Hero"));
    gameplay::Footsteps footsteps(w.session);
    scene::Entity& player = w.entity("Player");
    for (int i = 0; i <= 8; ++i) {
        w.moveTo("Player", {0.25f * float(i), 5.0f * float(i), 0}); // climbing is not walking
        footsteps.step(i, player, "wood");
    }
    w.moveTo("Player", {30, 0, 0}); // a teleport
    footsteps.step(9, player, "wood");
    ASSERT_EQ(w.session.noiseLog.size(), 2u);
    EXPECT_EQ(w.session.noiseLog[0].tick, 3); // 0.75 m
    EXPECT_EQ(w.session.noiseLog[1].tick, 6);
    EXPECT_EQ(w.session.noiseLog[1].position, glm::vec3(1.5f, 30, 0));
    EXPECT_FLOAT_EQ(w.session.noiseLog[1].loudness, 0.36f);
    EXPECT_EQ(w.session.noiseLog[1].kind, "footstep");
}
