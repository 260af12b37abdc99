// The render façade (engine::View) and the HUD's values from the game:
// health from the player's Health, light from the lights around the player, sound from the
// player's SoundSource noise; `kage play` draws through the same View.

#include "runtime/engine/Engine.h"
#include "runtime/engine/View.h"
#include "runtime/geometry/Lighting.h"
#include "runtime/io/Xml.h"
#include "runtime/scene/Entity.h"
#include "runtime/scene/Scene.h"
#include "tests/render/RenderTestSupport.h"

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
        <entity name="Player" template="SilenceOfNight/Ninja">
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
    EXPECT_FLOAT_EQ(v.health, 0.5f);
    EXPECT_FLOAT_EQ(v.sound, 0.6f);     // the loudest of the player's sounds
    EXPECT_NEAR(v.light, 0.25f, 1e-5f); // (1 - 3/6)^2 from the lamp, no ambient
    scene::Entity* player = m_engine.entities().find("Player");
    ASSERT_TRUE(player);
    player->component("Health")->set("health", 20.0);
    player->component("Transform")->set("position", glm::vec3(0, 0, 10)); // out of the lamp's reach
    v = engine::playerHudValues(m_engine, glm::vec3(0.1f));
    EXPECT_FLOAT_EQ(v.health, 0.25f);
    EXPECT_NEAR(v.light, 0.1f, 1e-5f); // the ambient only
    player->component("Health")->set("health", 0.0);
    EXPECT_FLOAT_EQ(engine::playerHudValues(m_engine).health, 0.0f);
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
    m_engine.entities().find("Player")->component("Health")->set("health", 8.0);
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
