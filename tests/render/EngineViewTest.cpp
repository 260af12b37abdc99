// The render façade (engine::View) and the HUD from the game: health from the player's (the
// PlayerController entity's) Health, light from the lights around the player, sound from the
// player's SoundSource noise and noise events, the session's notifications and its end screen;
// `kage play` draws through the same View.

#include "runtime/engine/Engine.h"
#include "runtime/engine/View.h"
#include "runtime/geometry/Lighting.h"
#include "runtime/io/Xml.h"
#include "runtime/lighting/LightComponents.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/Scene.h"
#include "tests/render/RenderTestSupport.h"

#include <algorithm>
#include <cmath>

using namespace kage;

namespace {

render::Light pointLight(glm::vec3 at, float range, float intensity = 1) {
    render::Light l;
    l.position = at;
    l.range = range;
    l.intensity = intensity;
    return l;
}

TEST(LightLevel, FollowsTheLitShadersAttenuationAndClamps) {
    std::vector<render::Light> lights{pointLight({0, 0, 0}, 10)};
    EXPECT_FLOAT_EQ(geometry::lightLevelAt(lights, {0, 0, 0}), 1.0f);
    EXPECT_FLOAT_EQ(geometry::lightLevelAt(lights, {5, 0, 0}), 0.25f); // (1 - 5/10)^2
    EXPECT_FLOAT_EQ(geometry::lightLevelAt(lights, {12, 0, 0}), 0.0f);
    // Colour counts as luminance; ambient adds; the sum is clamped to 1.
    lights[0].colour = {0, 0, 1};
    EXPECT_NEAR(geometry::lightLevelAt(lights, {0, 0, 0}), 0.0722f, 1e-5f);
    EXPECT_NEAR(geometry::lightLevelAt(lights, {20, 0, 0}, glm::vec3(0.1f)), 0.1f, 1e-5f);
    lights.push_back(pointLight({0, 0, 0}, 10, 5));
    EXPECT_FLOAT_EQ(geometry::lightLevelAt(lights, {1, 0, 0}), 1.0f);
    // A box lights only inside; a sound halo is not light.
    render::Light box;
    box.type = render::LightType::Box;
    box.position = {0, 0, 0};
    box.extents = {2, 2, 2};
    EXPECT_GT(geometry::lightLevelAt({box}, {0.5f, 0, 0}), 0.5f);
    EXPECT_FLOAT_EQ(geometry::lightLevelAt({box}, {2.5f, 0, 0}), 0.0f);
    box.halo = true;
    EXPECT_FLOAT_EQ(geometry::lightLevelAt({box}, {0, 0, 0}), 0.0f);
    render::Light moon;
    moon.type = render::LightType::Directional;
    moon.intensity = 0.3f;
    EXPECT_FLOAT_EQ(geometry::lightLevelAt({moon}, {100, 0, 100}), 0.3f);
}

class EngineView : public ::testing::Test {
protected:
    void SetUp() override {
        core::Diagnostics d;
        ASSERT_TRUE(
            m_engine.loadProject(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight", "", d))
            << d.toString();
        const char* xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<scene name="HudValues">
    <entities>
        <entity name="Player">
            <component name="Health" type="Health">
                <property name="maxHealth" value="100"/>
                <property name="health" value="10"/>
            </component>
        </entity>
        <!-- The player: the Ninja has the PlayerController (the entity named Player above is not
             the player). -->
        <entity name="Hero" template="SilenceOfNight/Ninja">
            <component name="Transform">
                <property name="position" value="0 0 0"/>
            </component>
            <component name="Health">
                <property name="maxHealth" value="80"/>
                <property name="health" value="40"/>
            </component>
            <component name="Steps" type="SoundSource">
                <property name="noise" value="0.6"/>
            </component>
            <component name="Breath" type="SoundSource">
                <property name="noise" value="0.2"/>
            </component>
        </entity>
        <entity name="Lamp" template="Base/Light">
            <component name="Transform">
                <property name="position" value="0 0 3"/>
            </component>
            <component name="Light">
                <property name="range" value="6"/>
            </component>
        </entity>
        <entity name="Ground" template="SilenceOfNight/Ground"/>
    </entities>
</scene>)";
        auto document = io::parseXml(xml, "HudValues.kscene", d);
        ASSERT_TRUE(document) << d.toString();
        auto scene = scene::sceneFromXml(*document, d);
        ASSERT_TRUE(scene) << d.toString();
        ASSERT_TRUE(m_engine.loadScene(*scene, d)) << d.toString();
    }
    engine::Engine m_engine;
};

TEST_F(EngineView, HudValuesComeFromThePlayersHealthLightAndNoise) {
    render::HudValues v = engine::playerHudValues(m_engine, glm::vec3(0));
    EXPECT_FLOAT_EQ(v.health, 0.5f);    // Hero's 40 / 80: the entity named Player is not the player
    EXPECT_FLOAT_EQ(v.sound, 0.6f);     // the loudest of the player's sounds
    EXPECT_NEAR(v.light, 0.25f, 1e-5f); // (1 - 3/6)^2 from the lamp, no ambient
    scene::Entity* player = m_engine.entities().find("Hero");
    ASSERT_TRUE(player);
    player->component("Health")->set("health", 20.0);
    player->component("Transform")->set("position", glm::vec3(0, 0, 10)); // out of the lamp's reach
    v = engine::playerHudValues(m_engine, glm::vec3(0.1f));
    EXPECT_FLOAT_EQ(v.health, 0.25f);
    EXPECT_NEAR(v.light, 0.1f, 1e-5f); // the ambient only
    player->component("Health")->set("health", 0.0);
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine).health, 0.0f);
    // The light bar is the light level perception reads: one function.
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine, glm::vec3(0.1f)).light,
                    lighting::lightLevelAt(m_engine.entities(), glm::vec3(0, 0, 10),
                                           m_engine.simulatedSeconds(), glm::vec3(0.1f)));
}

TEST_F(EngineView, TheSoundBarFollowsThePlayersNoiseEventsAsTheyFade) {
    scene::Entity* player = m_engine.entities().find("Hero");
    ASSERT_TRUE(player);
    player->component("Steps")->set("noise", 0.0);
    player->component("Breath")->set("noise", 0.0);
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine).sound, 0.0f);
    auto& log = m_engine.session().noiseLog;
    log.push_back({m_engine.ticks(), {0, 0, 0}, 0.9f, "Lamp", "floorboard"}); // not the player's
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine).sound, 0.0f);
    log.push_back({m_engine.ticks(), {0, 0, 0}, 0.8f, "Hero", "footstep"});
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine).sound, 0.8f);
    // Half the window later it has faded to half; after the window it is gone.
    const int window = int(std::lround(engine::kHudNoiseSeconds / m_engine.fixedStep()));
    for (int i = 0; i < window / 2; ++i)
        m_engine.step();
    EXPECT_NEAR(engine::playerHudValues(m_engine).sound, 0.4f, 0.02f);
    for (int i = window / 2; i < window; ++i)
        m_engine.step();
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine).sound, 0.0f);
}

TEST_F(EngineView, SessionNotificationsBecomeHudNotificationsOnce) {
    engine::View view(m_engine);
    view.update();
    EXPECT_EQ(view.hud().pendingNotifications(), 0);
    m_engine.session().notifications.push_back("Health pack");
    view.update();
    EXPECT_EQ(view.hud().pendingNotifications(), 1);
    view.update(); // seen already: not queued again
    EXPECT_EQ(view.hud().pendingNotifications(), 1);
    m_engine.session().notifications.push_back("Scroll");
    m_engine.session().notifications.push_back("Weapon amplifier");
    view.update();
    EXPECT_EQ(view.hud().pendingNotifications(), 3);
}

TEST_F(EngineView, TheEndScreenSaysHowTheMissionEndedWithTheScore) {
    engine::View view(m_engine);
    view.update();
    EXPECT_EQ(view.hud().screen(), render::HudScreen::Playing);
    gameplay::Session& session = m_engine.session();
    session.score.pickups = 2;
    session.score.detections = 1;
    session.score.awards = {"Ghost"};
    session.ended = "caught";
    view.update();
    EXPECT_EQ(view.hud().screen(), render::HudScreen::End);
    EXPECT_EQ(view.hud().endSummary().title, "You were caught");
    const auto& lines = view.hud().endSummary().lines;
    EXPECT_NE(std::find(lines.begin(), lines.end(), "Pickups 2"), lines.end());
    EXPECT_NE(std::find(lines.begin(), lines.end(), "Detections 1"), lines.end());
    EXPECT_NE(std::find(lines.begin(), lines.end(), "Award: Ghost"), lines.end());
    session.ended = "target reached";
    view.update();
    EXPECT_EQ(view.hud().endSummary().title, "Mission complete");
    session.ended.reset(); // a new play
    view.update();
    EXPECT_EQ(view.hud().screen(), render::HudScreen::Playing);
}

/** Mean of the red, green and blue channels over a rectangle of an image. */
double meanBrightness(const render::Image& image, int x0, int y0, int x1, int y1) {
    double sum = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            sum += image.at(x, y)[0] + image.at(x, y)[1] + image.at(x, y)[2];
    return sum / double((x1 - x0) * (y1 - y0) * 3);
}

/** Pixels of a rectangle that differ between two images by more than 24 in any channel. */
int changedPixels(const render::Image& a, const render::Image& b, int x0, int y0, int x1, int y1) {
    int changed = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])) > 24) {
                    ++changed;
                    break;
                }
    return changed;
}

TEST_F(EngineView, TheEndScreenDimsTheFrameAndANotificationIsDrawn) {
    constexpr int kW = 320, kH = 200;
    ASSERT_TRUE(render::test::sharedContext(kW, kH).ok());
    engine::View view(m_engine);
    core::Diagnostics d;
    ASSERT_TRUE(view.initialize(d)) << d.toString();
    const render::Camera camera = render::Camera::lookAt({0, 6, 10}, {0, 0, 0});
    auto frame = [&](double clock) {
        view.update();
        view.render(camera, kW, kH, clock, d);
        EXPECT_FALSE(d.hasErrors()) << d.toString();
        return view.renderer().readPixels();
    };
    const render::Image playing = frame(0);
    // A notification: its animation and caption appear at the top centre of the frame.
    m_engine.session().notifications.push_back("Health pack");
    const render::Image notified = frame(0.1);
    EXPECT_GT(changedPixels(playing, notified, kW / 4, 0, kW * 3 / 4, kH / 3), 200);
    EXPECT_EQ(changedPixels(playing, notified, 0, kH / 2, kW / 4, kH), 0); // bars unchanged
    // The end: the frame is dimmed, the title written over it in light letters.
    m_engine.session().ended = "target reached";
    const render::Image ended = frame(0.2);
    // Where no letters are (the left margin, above the bars), the frame is dimmed.
    const double before = meanBrightness(playing, 0, 0, 12, kH / 2);
    EXPECT_GT(before, 3); // the night scene under the lamp and the moon
    EXPECT_LT(meanBrightness(ended, 0, 0, 12, kH / 2), 0.5 * before) << before;
    int bright = 0; // title pixels, in the title's band
    for (int y = int(kH * 0.3); y < int(kH * 0.3) + 7 * 4; ++y)
        for (int x = 0; x < kW; ++x)
            if (ended.at(x, y)[0] > 200 && ended.at(x, y)[1] > 160) ++bright;
    EXPECT_GT(bright, 100);
    int brightBefore = 0;
    for (int y = int(kH * 0.3); y < int(kH * 0.3) + 7 * 4; ++y)
        for (int x = 0; x < kW; ++x)
            if (playing.at(x, y)[0] > 200 && playing.at(x, y)[1] > 160) ++brightBefore;
    EXPECT_LT(brightBefore, bright / 4);
}

TEST_F(EngineView, DrawsTheSceneAndFeedsTheHudEachUpdate) {
    ASSERT_TRUE(render::test::sharedContext(128, 72).ok());
    engine::View view(m_engine);
    core::Diagnostics d;
    ASSERT_TRUE(view.initialize(d)) << d.toString();
    m_engine.step();
    view.update();
    EXPECT_FLOAT_EQ(view.hud().values().health, 0.5f);
    EXPECT_FLOAT_EQ(view.hud().values().sound, 0.6f);
    EXPECT_GT(view.hud().values().light, 0.25f); // the lamp plus the renderer's ambient
    render::Camera camera = render::Camera::lookAt({0, 6, 10}, {0, 0, 0});
    view.render(camera, 128, 72, 0.0, d);
    EXPECT_FALSE(d.hasErrors()) << d.toString();
    EXPECT_GE(view.renderer().statistics().lights, 1);
    EXPECT_GT(view.renderer().statistics().drawCalls, 2); // scene + HUD panel and bars
    m_engine.entities().find("Hero")->component("Health")->set("health", 8.0);
    m_engine.step();
    view.update();
    EXPECT_FLOAT_EQ(view.hud().values().health, 0.1f);
    // A host may drive the HUD itself.
    view.setHudFromGame(false);
    view.hud().setValues({.health = 0.9f});
    view.update();
    EXPECT_FLOAT_EQ(view.hud().values().health, 0.9f);
}

} // namespace
