// RulesSystem: pickups, death, the score keeper and its awards, the mission's end and the
// statistics file, on hand-made worlds stepped by hand (the player moved by its Transform).

#include "tests/gameplay/GameplayWorld.h"

#include "runtime/gameplay/Components.h"
#include "runtime/gameplay/Events.h"
#include "runtime/gameplay/RulesSystem.h"
#include "runtime/gameplay/Statistics.h"
#include "runtime/gameplay/TriggerRules.h"
#include "runtime/io/File.h"

#include <filesystem>
#include <unistd.h>

using namespace kage;
using kage::test::entityXml;

namespace {

struct RulesWorld : test::GameplayWorld {
    std::string statisticsFile;
    gameplay::RulesSystem rules{session, statisticsFile};
    gameplay::TriggerRules triggers{session};

    void start(const std::string& body, const std::string& score = "") {
        load(body, score.empty() ? "" : score);
        scene::WorldContext world = context();
        core::Diagnostics d;
        rules.load(world, d);
        ASSERT_FALSE(d.hasErrors()) << d.toString();
    }
    /** One step of the rules as the engine runs it: between beginTick and endTick. */
    void step() {
        entities->beginTick();
        scene::WorldContext world = context();
        rules.step(world);
        entities->endTick();
        ++tick;
    }
    void enter(const std::string& volume, const std::string& who) {
        scene::WorldContext world = context();
        triggers.enter(world, entity(volume), entity(who));
    }
    double health(const std::string& who) {
        return entity(who).component("Health")->value<double>("health");
    }
    void damage(const std::string& who, double amount) {
        auto* h = entity(who).find<gameplay::Health>();
        h->set("health", std::max(0.0, double(h->health) - amount));
    }
};

std::string keeper(const std::vector<std::pair<std::string, std::string>>& values) {
    return entityXml("priScore", "Keeper", values);
}

} // namespace

TEST(Pickups, AHealthPackIsCollectedWhenThePlayerReachesIt) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero", {{"Health.health", "40"}}) +
            entityXml("Medkit", "Item",
                      {{"Transform.position", "0 0.5 -3"},
                       {"Pickup.kind", "health"},
                       {"Pickup.amount", "25"},
                       {"Pickup.score", "10"},
                       {"Pickup.radius", "0.5"}}));
    // The capsule (radius 0.3) reaches 0.5 m of the item at z = -2.2: not at -2.1.
    w.moveTo("Player", {0, 0, -2.1f});
    w.step();
    EXPECT_TRUE(w.session.pickups.empty());
    w.moveTo("Player", {0, 0, -2.2f});
    w.step();
    EXPECT_EQ(w.session.pickups, (std::vector<std::string>{"Medkit"}));
    EXPECT_EQ(w.session.notifications, (std::vector<std::string>{"Health pack +25"}));
    EXPECT_DOUBLE_EQ(w.health("Player"), 65);
    EXPECT_EQ(w.session.score.pickups, 1);
    EXPECT_EQ(w.session.score.points, 10);
    EXPECT_EQ(w.entities->find("Medkit"), nullptr); // destroyed at the end of the tick
    w.step();
    EXPECT_EQ(w.session.pickups.size(), 1u);
}

TEST(Pickups, AHealthPackHealsNoMoreThanMaxHealth) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero", {{"Health.health", "90"}}) +
            entityXml("Medkit", "Item", {{"Pickup.kind", "health"}, {"Pickup.amount", "25"}}));
    w.step();
    EXPECT_DOUBLE_EQ(w.health("Player"), 100);
}

TEST(Pickups, KindsNotifyAndScoreTheirOwnWay) {
    RulesWorld w;
    w.start(
        entityXml("Player", "Hero") +
        entityXml("Amp", "Item",
                  {{"Pickup.kind", "amplifier"}, {"Pickup.amount", "2"}, {"Pickup.score", "5"}}) +
        entityXml("Vase", "Item", {{"Pickup.kind", "artefact"}, {"Pickup.score", "300"}}) +
        entityXml("Scroll1", "Item", {{"Transform.position", "0 0 9"}}));
    std::vector<std::string> kinds;
    auto s = w.entities->events().subscribe<gameplay::PickupCollected>(
        [&](const gameplay::PickupCollected& p) { kinds.push_back(p.pickup + ":" + p.kind); });
    w.step();
    EXPECT_EQ(w.session.pickups, (std::vector<std::string>{"Amp", "Vase"}));
    EXPECT_EQ(w.session.notifications,
              (std::vector<std::string>{"Weapon amplifier +2", "Artefact +300"}));
    EXPECT_EQ(kinds, (std::vector<std::string>{"Amp:amplifier", "Vase:artefact"}));
    EXPECT_FLOAT_EQ(w.session.damageBonus, 2);
    EXPECT_EQ(w.session.score.points, 305);
    w.moveTo("Player", {0, 0, 9});
    w.step();
    EXPECT_EQ(w.session.notifications.back(), "Scroll +100");
}

TEST(Death, ThePlayerDyingEndsTheMissionCaught) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Medkit", "Item", {{"Pickup.kind", "health"}}));
    std::vector<std::string> died;
    auto s = w.entities->events().subscribe<gameplay::Died>(
        [&](const gameplay::Died& d) { died.push_back(d.name + (d.player ? " player" : "")); });
    w.moveTo("Player", {0, 0, 30});
    for (int i = 0; i < 5; ++i)
        w.step();
    w.damage("Player", 60);
    w.step();
    EXPECT_FALSE(w.session.ended);
    w.damage("Player", 60); // between steps: the step begun last is 5
    EXPECT_EQ(died, (std::vector<std::string>{"Player player"}));
    ASSERT_TRUE(w.session.ended);
    EXPECT_EQ(*w.session.ended, "caught");
    EXPECT_EQ(w.session.endedTick, 5);
    EXPECT_EQ(w.session.endTitle, "You were caught");
    EXPECT_TRUE(w.entity("Player").find<gameplay::Health>()->dead());
    // The dead stay dead (no second Died), and after the end nothing is collected.
    w.damage("Player", 10);
    EXPECT_EQ(died.size(), 1u);
    w.moveTo("Player", {0, 0, 0});
    w.step();
    EXPECT_TRUE(w.session.pickups.empty());
}

TEST(Death, HealFailsOnTheDead) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero"));
    scene::Component* health = w.entity("Player").component("Health");
    const scene::CommandDesc* heal = health->type().command("Heal");
    const scene::CommandDesc* hurt = health->type().command("TakeDamage");
    EXPECT_EQ(hurt->run(*health, {100.0}).output, "0");
    scene::CommandResult r = heal->run(*health, {5.0});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.output, "`Player` is dead");
    EXPECT_DOUBLE_EQ(w.health("Player"), 0);
}

TEST(Death, ADeadGuardIsAKill) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
                entityXml("Guard2", "Sentry"),
            keeper({{"Score.killPoints", "40"}}));
    w.step();
    w.damage("Guard1", 100);
    EXPECT_EQ(w.session.score.kills, 1);
    EXPECT_EQ(w.session.score.points, 40);
    EXPECT_FALSE(w.session.ended);
}

TEST(Score, AlertsAndDetectionsCostTheirPenalties) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
                entityXml("Vase", "Item", {{"Pickup.score", "300"}}),
            keeper({{"Score.alertPenalty", "50"}, {"Score.detectionPenalty", "20"}}));
    w.step(); // the vase: +300
    w.entities->events().emit(gameplay::PlayerDetected{"Guard1"});
    w.entities->events().emit(gameplay::AgentAlerted{"Guard1"});
    w.entities->events().emit(gameplay::AgentAlerted{"Guard1"});
    EXPECT_EQ(w.session.score.detections, 1);
    EXPECT_EQ(w.session.score.alerts, 2);
    EXPECT_EQ(w.session.score.points, 300 - 20 - 100);
}

TEST(MissionEnd, EnteringTheTargetVolumeEndsTheRunWithTheAwards) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Exit", "Box") +
                entityXml("Vase", "Item", {{"Pickup.score", "300"}}),
            keeper({{"Score.target", "Exit"}, {"Score.targetPoints", "1000"}}));
    w.step();
    w.step();
    w.enter("Exit", "Player"); // as the trigger stage of step 1 would
    ASSERT_TRUE(w.session.ended);
    EXPECT_EQ(*w.session.ended, "target reached");
    EXPECT_EQ(w.session.endedTick, 1);
    EXPECT_EQ(w.session.endTitle, "Mission complete");
    EXPECT_EQ(w.session.score.points, 1300);
    EXPECT_EQ(w.session.score.awards, (std::vector<std::string>{"Ghost", "Collector"}));
    w.damage("Player", 100); // dying after the end changes nothing
    EXPECT_EQ(*w.session.ended, "target reached");
}

TEST(MissionEnd, AGuardEnteringTheTargetDoesNotEndIt) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
                entityXml("Exit", "Box", {{"Trigger.filter", "any"}}),
            keeper({{"Score.target", "Exit"}}));
    w.enter("Exit", "Guard1");
    EXPECT_FALSE(w.session.ended);
}

TEST(MissionEnd, ReachingATargetWithoutAVolume) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") +
                entityXml("Shrine", "Crate", {{"Transform.position", "0 0 -10"}}),
            keeper({{"Score.target", "Shrine"}, {"Score.targetRadius", "2"}}));
    for (int i = 0; i < 20 && !w.session.ended; ++i) {
        w.moveTo("Player", {0, 0, -0.5f * float(i)});
        w.step();
    }
    ASSERT_TRUE(w.session.ended);
    EXPECT_EQ(*w.session.ended, "target reached");
    EXPECT_EQ(w.session.endedTick, 16); // z = -8 is the first within 2 m of -10
}

TEST(Awards, EveryGuardKilledUnseenIsAnAssassin) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
                entityXml("Guard2", "Sentry") + entityXml("Exit", "Box"),
            keeper({{"Score.target", "Exit"}}));
    w.damage("Guard1", 100);
    w.damage("Guard2", 100);
    w.enter("Exit", "Player");
    EXPECT_EQ(w.session.score.awards, (std::vector<std::string>{"Ghost", "Assassin"}));
}

TEST(Awards, EveryGuardNoticingAndKilledIsAWarrior) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
                entityXml("Guard2", "Sentry") + entityXml("Exit", "Box"),
            keeper({{"Score.target", "Exit"}}));
    w.entities->events().emit(gameplay::PlayerDetected{"Guard1"});
    w.entities->events().emit(gameplay::PlayerDetected{"Guard2"});
    w.damage("Guard1", 100);
    w.damage("Guard2", 100);
    w.enter("Exit", "Player");
    EXPECT_EQ(w.session.score.awards, (std::vector<std::string>{"Warrior"}));
}

TEST(Awards, OneGuardLeftStandingEarnsNoKillAward) {
    RulesWorld w;
    w.start(entityXml("Player", "Hero") + entityXml("Guard1", "Sentry") +
                entityXml("Guard2", "Sentry") + entityXml("Exit", "Box"),
            keeper({{"Score.target", "Exit"}}));
    w.entities->events().emit(gameplay::AgentAlerted{"Guard2"});
    w.damage("Guard1", 100);
    w.enter("Exit", "Player");
    EXPECT_TRUE(w.session.score.awards.empty());
}

TEST(Statistics, TheFileHoldsTheSessionAtTheEnd) {
    RulesWorld w;
    std::string dir = ::testing::TempDir() + "kage-stats-" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    w.statisticsFile = dir + "/stats.json";
    w.start(entityXml("Player", "Hero") + entityXml("Exit", "Box") +
                entityXml("Vase", "Item", {{"Pickup.kind", "artefact"}, {"Pickup.score", "300"}}),
            keeper({{"Score.target", "Exit"}, {"Score.targetPoints", "500"}}));
    w.step();
    w.step();
    w.entities->events().emit(gameplay::AgentAlerted{"Guard9"});
    EXPECT_FALSE(std::filesystem::exists(w.statisticsFile)); // written at the end
    w.enter("Exit", "Player");
    auto text = io::readTextFile(w.statisticsFile, 1 << 16);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, "{\"ended\":\"target reached\",\"endTitle\":\"Mission complete\","
                     "\"endedTick\":1,\"ticks\":2,\"points\":750,\"pickups\":1,"
                     "\"detections\":0,\"alerts\":1,\"kills\":0,"
                     "\"awards\":[\"Collector\"],\"collected\":[\"Vase\"]}\n");
    EXPECT_EQ(gameplay::statisticsJson({}),
              "{\"ended\":null,\"endTitle\":null,\"endedTick\":-1,\"ticks\":0,\"points\":0,"
              "\"pickups\":0,\"detections\":0,\"alerts\":0,\"kills\":0,\"awards\":[],"
              "\"collected\":[]}");
    std::filesystem::remove_all(dir);
}
