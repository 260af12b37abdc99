// The rules in play: the Reference scenes loaded through the engine, the player walking under
// scripted input (1.5 m/s, 0.025 m a tick at 60 Hz) into triggers, pickups, floorboards, a
// mission target and a trap.

#include "runtime/engine/Engine.h"
#include "runtime/gameplay/InputSystem.h"
#include "runtime/gameplay/Statistics.h"
#include "runtime/gameplay/TriggerSystem.h"
#include "runtime/io/File.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace kage;

namespace {

struct Press {
    long long tick;
    std::string action;
    float value;
};

/** An engine playing Reference/scenes/SCENE with these presses as its scripted input. */
struct Play {
    engine::Engine engine;

    explicit Play(const std::string& scene, const std::vector<Press>& presses,
                  const std::string& statisticsFile = "") {
        ::setenv("KAGE_MODULE_PATH", KAGE_BINARY_DIR "/modules", 0);
        engine.setStatisticsFile(statisticsFile);
        core::Diagnostics d;
        bool loaded = engine.loadProject(KAGE_SOURCE_DIR "/projects/SilenceOfNight",
                                         "Reference/scenes/" + scene, d);
        EXPECT_TRUE(loaded) << d.toString();
        if (!loaded) return;
        gameplay::InputScript script;
        script.file = scene + ".kinput";
        for (const Press& p : presses) {
            gameplay::InputEvent e;
            e.tick = p.tick;
            e.time = double(p.tick) / 60.0;
            e.action = p.action;
            e.value = p.value;
            script.events.push_back(e);
        }
        engine.input()->setScript(std::move(script));
    }
    void run(int ticks) {
        for (int i = 0; i < ticks; ++i)
            engine.step();
    }
    const gameplay::Session& session() const { return engine.session(); }
    double health(const std::string& who) {
        return engine.entities().find(who)->component("Health")->value<double>("health");
    }
};

std::string records(const gameplay::Session& session) {
    std::string text;
    for (const auto& r : session.triggerLog)
        text += std::to_string(r.tick) + " " + r.trigger + " " + r.event + " " + r.entity + "\n";
    return text;
}

std::vector<gameplay::NoiseEvent> noisesOf(const std::vector<gameplay::NoiseEvent>& noises,
                                           const std::string& kind) {
    std::vector<gameplay::NoiseEvent> chosen;
    for (const auto& n : noises)
        if (n.kind == kind) chosen.push_back(n);
    return chosen;
}

const gameplay::TriggerSystem* triggers(const engine::Engine& engine) {
    for (const auto& system : engine.systems())
        if (auto* t = dynamic_cast<const gameplay::TriggerSystem*>(system.get())) return t;
    return nullptr;
}

} // namespace

TEST(Play, OnceFiresOnceAndTheBellOnEveryEntry) {
    // Forward to z = -7.5 and back: through the gate (z -3, once) and the bell (z -6) twice.
    Play play("TriggerOnce.kscene",
              {{0, "MoveForward", 1}, {300, "MoveForward", 0}, {300, "MoveBack", 1}});
    play.run(620);
    // The capsule (radius 0.3) touches the gate (z -2.5..-3.5) from z = -2.2, after 88 ticks,
    // and clears it past -3.8; the bell (z -5.5..-6.5) from -5.2 to -6.8, and back from tick
    // 300 (z = -7.5). The gate's second pass (ticks 448..512) is not logged: once.
    EXPECT_EQ(records(play.session()), "0 GuardPost enter Sentry\n"
                                       "88 Gate enter Player\n"
                                       "151 Gate leave Player\n"
                                       "207 Bell enter Player\n"
                                       "271 Bell leave Player\n"
                                       "328 Bell enter Player\n"
                                       "392 Bell leave Player\n");
    EXPECT_DOUBLE_EQ(play.health("Player"), 100 - 10 - 3 - 1 - 1);
    EXPECT_DOUBLE_EQ(play.health("Sentry"), 95); // the guard post, entered at the start
    EXPECT_TRUE(play.session().runtimeErrors.empty());
}

TEST(Play, AFloorboardCreaksWhereThePlayerStepsOnIt) {
    Play play("Floorboard.kscene", {{0, "MoveForward", 1}});
    const scene::Entity& player = *play.engine.entities().find("Player");
    const scene::Component& transform = *player.component("Transform");
    glm::vec3 stepped{0.0f};
    auto creaks = [&] { return noisesOf(play.session().noiseLog, "floorboard"); };
    while (creaks().empty() && play.engine.ticks() < 200) {
        play.run(1);
        stepped = transform.value<glm::vec3>("position");
    }
    ASSERT_EQ(creaks().size(), 1u);
    EXPECT_EQ(noisesOf(play.session().noises, "floorboard").size(), 1u); // this tick's
    const gameplay::NoiseEvent creak = creaks()[0];
    // The boards span z -2..-4: the capsule touches them from z = -1.7, after 68 ticks.
    EXPECT_EQ(creak.tick, 68);
    EXPECT_EQ(creak.position, stepped); // where the player stood when it creaked
    EXPECT_NEAR(creak.position.z, -1.725f, 1e-4f);
    EXPECT_FLOAT_EQ(creak.loudness, 0.45f);
    EXPECT_EQ(creak.source, "Player");
    EXPECT_EQ(creak.kind, "floorboard");
    EXPECT_EQ(triggers(play.engine)->surfaceOf(player), "floorboard");
    play.run(131);
    EXPECT_TRUE(noisesOf(play.session().noises, "floorboard").empty()); // cleared each step
    EXPECT_EQ(creaks().size(), 1u);
    EXPECT_EQ(records(play.session()), "68 Boards enter Player\n171 Boards leave Player\n");
    EXPECT_EQ(triggers(play.engine)->surfaceOf(player), "none");
}

TEST(Play, AHealthPackIsCollectedOnTheWay) {
    Play play("PickupHealth.kscene", {{0, "MoveForward", 1}});
    play.run(120);
    EXPECT_EQ(play.session().pickups, (std::vector<std::string>{"Medkit"}));
    EXPECT_EQ(play.session().notifications, (std::vector<std::string>{"Health pack +25"}));
    EXPECT_DOUBLE_EQ(play.health("Player"), 65);
    EXPECT_EQ(play.engine.entities().find("Medkit"), nullptr);
    EXPECT_NE(play.engine.entities().find("Scroll"), nullptr);
    EXPECT_EQ(play.session().score.points, 50);
    EXPECT_EQ(play.engine.report().player.health, 65);
}

TEST(Play, ACommandFailingWhilePlayingIsLoggedAndPlayGoesOn) {
    Play play("TriggerErrors.kscene", {{0, "MoveForward", 1}});
    play.run(200);
    ASSERT_EQ(play.session().runtimeErrors.size(), 1u);
    // Line 33 holds the onEnter property; column 42 is its value.
    EXPECT_EQ(play.session().runtimeErrors[0],
              KAGE_SOURCE_DIR "/packages/Reference/scenes/TriggerErrors.kscene:33:42: error: "
                              "trigger `Porch`: onEnter line 1, column 1: unknown entity `Medkit`");
    EXPECT_DOUBLE_EQ(play.health("Player"), 100 - 5); // the second line ran
    EXPECT_EQ(records(play.session()), "127 Porch enter Player\n191 Porch leave Player\n");
}

TEST(Play, TheMissionTargetEndsTheRun) {
    std::string dir = ::testing::TempDir() + "kage-mission-" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    Play play("MissionTarget.kscene", {{0, "MoveForward", 1}}, dir + "/stats.json");
    play.run(300);
    ASSERT_TRUE(play.session().ended);
    EXPECT_EQ(*play.session().ended, "target reached");
    EXPECT_EQ(play.session().endedTick, 127); // the exit's face at z -3.5 touched from -3.2
    EXPECT_EQ(play.session().endTitle, "Mission complete");
    EXPECT_EQ(play.session().pickups, (std::vector<std::string>{"Vase"}));
    EXPECT_EQ(play.session().score.awards, (std::vector<std::string>{"Ghost", "Collector"}));
    EXPECT_EQ(records(play.session()), "127 Exit enter Player\n"); // nothing after the end
    auto text = io::readTextFile(dir + "/stats.json", 1 << 16);
    ASSERT_TRUE(text);
    EXPECT_EQ(*text, "{\"ended\":\"target reached\",\"endTitle\":\"Mission complete\","
                     "\"endedTick\":127,\"ticks\":128,\"points\":800,\"pickups\":1,"
                     "\"detections\":0,\"alerts\":0,\"kills\":0,"
                     "\"awards\":[\"Ghost\",\"Collector\"],\"collected\":[\"Vase\"]}\n");
    engine::PlayReport report = play.engine.report();
    EXPECT_EQ(report.ended, "target reached");
    EXPECT_NE(report.toJson().find("\"ended\":\"target reached\""), std::string::npos);
    // The end screen is up: the player stops answering MoveForward where it stood.
    glm::vec3 atEnd = report.player.position;
    play.run(60);
    EXPECT_LT(glm::distance(play.engine.report().player.position, atEnd), 0.02f);
    std::filesystem::remove_all(dir);
}

TEST(Play, DeathEndsTheRunCaught) {
    Play play("MissionCaught.kscene", {{0, "MoveForward", 1}});
    play.run(300);
    ASSERT_TRUE(play.session().ended);
    EXPECT_EQ(*play.session().ended, "caught");
    EXPECT_EQ(play.session().endedTick, 48); // the spikes' face at z -1.5 touched from -1.2
    EXPECT_EQ(play.session().endTitle, "You were caught");
    EXPECT_TRUE(play.engine.report().player.dead);
    // The player walks on (the player system is not the rules') through the exit at tick 127,
    // but after the end no trigger fires.
    EXPECT_EQ(records(play.session()), "48 Spikes enter Player\n");
}

TEST(Play, FootstepsEveryStrideAreLouderOnTheBoards) {
    // 0.025 m a tick: a footstep each 30 ticks (0.75 m), walking (loudness 0.3), on the
    // floorboards 1.5 times as loud.
    Play play("Floorboard.kscene", {{0, "MoveForward", 1}});
    play.run(240);
    std::string steps;
    for (const gameplay::NoiseEvent& n : noisesOf(play.session().noiseLog, "footstep")) {
        EXPECT_EQ(n.source, "Player");
        steps += std::to_string(n.tick) + "@" + std::to_string(std::lround(n.loudness * 100)) + " ";
    }
    // Tick 0 only finds the player; 0.75 m is walked (in float sums) by tick 31, then every 30
    // ticks. The boards are under the player from tick 68 to 171.
    EXPECT_EQ(steps, "31@30 61@30 91@45 120@45 150@45 180@30 210@30 ");
}

TEST(Play, SneakingIsQuieter) {
    Play play("Floorboard.kscene", {{0, "MoveForward", 1}, {0, "Sneak", 1}});
    play.run(120);
    auto steps = noisesOf(play.session().noiseLog, "footstep");
    ASSERT_FALSE(steps.empty());
    EXPECT_FLOAT_EQ(steps[0].loudness, 0.1f);
}
