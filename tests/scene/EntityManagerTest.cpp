#include "TestWorld.h"

#include "runtime/render/Particles.h"
#include "runtime/scene/Scene.h"

using namespace kage;

namespace {

void addLamp(test::TestWorld& world) {
    world.addTemplate("P", R"(<template name="Lamp">
        <component name="Transform" type="Transform"/>
        <component name="Light" type="Light"><property name="intensity" value="2"/></component>
    </template>)");
}

} // namespace

TEST(EntityManager, BuildsEntitiesFromTemplatesAndOverrides) {
    test::TestWorld world;
    addLamp(world);
    scene::EntityManager entities(world.registries, world.templates);
    scene::SceneEntity description;
    description.name = "Lamp1";
    description.templateName = "P/Lamp";
    description.setOverride("Transform", "position", "1 2 3");
    description.components.push_back({"Hum", "SoundSource", {}, {}, {}});
    scene::Entity& lamp = entities.create(description);
    EXPECT_EQ(lamp.componentNames(), (std::vector<std::string>{"Transform", "Light", "Hum"}));
    EXPECT_EQ(lamp.component("Transform")->value<glm::vec3>("position"), glm::vec3(1, 2, 3));
    EXPECT_DOUBLE_EQ(lamp.component("Light")->value<double>("intensity"), 2);
    EXPECT_DOUBLE_EQ(lamp.component("Light")->value<double>("range"), 10); // type default
    EXPECT_THROW(entities.create(description), core::Error);               // name taken
    EXPECT_EQ(entities.create("P/Lamp", "Lamp1").name(), "Lamp1_2");
    EXPECT_EQ(entities.componentCounts().at("Light"), 2);
}

TEST(EntityManager, BadValuesAreLocatedErrors) {
    test::TestWorld world;
    addLamp(world);
    scene::EntityManager entities(world.registries, world.templates);
    scene::SceneEntity description;
    description.name = "L";
    description.templateName = "P/Lamp";
    description.overrides.push_back({"Light", "intensity", "bright", {"s.kscene", 7, 30}});
    try {
        entities.create(description);
        FAIL() << "expected an error";
    } catch (const core::Error& e) {
        EXPECT_EQ(e.location().line, 7);
        EXPECT_NE(std::string(e.what()).find("`bright` is not a number"), std::string::npos);
    }
}

TEST(EntityManager, CreationAndDestructionDuringATickAreDeferred) {
    test::TestWorld world;
    addLamp(world);
    scene::EntityManager entities(world.registries, world.templates);
    entities.create("P/Lamp", "A");
    int created = 0;
    std::vector<std::string> destroyed;
    auto onCreate = entities.events().subscribe<scene::EntityCreated>(
        [&](const scene::EntityCreated&) { ++created; });
    auto onDestroy = entities.events().subscribe<scene::EntityDestroyed>(
        [&](const scene::EntityDestroyed& e) { destroyed.push_back(e.name); });
    entities.beginTick();
    for (scene::Entity* e : entities.entities()) { // iterating while changing the world is safe
        entities.create("P/Lamp", "B");
        entities.destroy(e->name());
    }
    EXPECT_EQ(entities.size(), 1u);
    EXPECT_TRUE(entities.find("A")->isPendingDestroy());
    EXPECT_FALSE(entities.find("B"));
    EXPECT_EQ(created, 0);
    entities.endTick();
    EXPECT_EQ(entities.names(), std::vector<std::string>{"B"});
    EXPECT_EQ(created, 1);
    EXPECT_EQ(destroyed, std::vector<std::string>{"A"});
}

TEST(Engine, PlaysTheDemoHeadless) {
    engine::Engine engine;
    core::Diagnostics d;
    ASSERT_TRUE(
        engine.loadProject(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight", "", d))
        << d.toString();
    for (int i = 0; i < 120; ++i)
        engine.step();
    engine::PlayReport report = engine.report();
    EXPECT_EQ(report.scene, "SilenceOfNight/scenes/Village.kscene");
    EXPECT_EQ(report.ticks, 120);
    EXPECT_DOUBLE_EQ(report.seconds, 2.0);
    EXPECT_EQ(report.primaryEntities, 4);
    EXPECT_GE(report.entities, 9);
    EXPECT_EQ(report.components.at("Transform"), report.entities - report.primaryEntities);
    scene::Entity* guard = engine.entities().find("Guard1");
    ASSERT_TRUE(guard);
    EXPECT_DOUBLE_EQ(guard->component("Health")->value<double>("maxHealth"), 80);
    // The guard's capsule stands on the ground (top at y = 0), a skin of 1 cm above it.
    const glm::vec3 feet = guard->component("Transform")->value<glm::vec3>("position");
    EXPECT_NEAR(feet.x, -6, 1e-4);
    EXPECT_NEAR(feet.y, 0, 0.02);
    EXPECT_NEAR(feet.z, 0, 1e-4);
    // The guards run the thesis's table; with nothing perceived they keep to their default state.
    ASSERT_EQ(report.agents.size(), 2u);
    EXPECT_EQ(report.agents[0].name, "Guard1");
    EXPECT_EQ(report.agents[0].state, "StatePatrol");
}

TEST(Engine, PlayingACopyLeavesTheDocumentAlone) {
    engine::Engine engine;
    core::Diagnostics d;
    ASSERT_TRUE(
        engine.loadProject(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight", "", d));
    scene::SceneDescription document = engine.scene();
    std::string before = io::writeXml(scene::sceneToXml(document));
    ASSERT_TRUE(engine.loadScene(document, d)) << d.toString();
    engine.entities().find("Guard1")->component("Health")->set("health", 1.0);
    EXPECT_EQ(io::writeXml(scene::sceneToXml(document)), before);
}

TEST(EntityManager, GenerationMovesWhenTheSetOfEntitiesChanges) {
    test::TestWorld world;
    addLamp(world);
    scene::EntityManager entities(world.registries, world.templates);
    const std::uint64_t start = entities.generation();
    entities.create("P/Lamp", "A");
    const std::uint64_t afterCreate = entities.generation();
    EXPECT_NE(afterCreate, start);
    entities.find("A")->component("Light"); // reading changes nothing
    EXPECT_EQ(entities.generation(), afterCreate);
    entities.beginTick();
    entities.create("P/Lamp", "B");
    entities.destroy("A");
    EXPECT_EQ(entities.generation(), afterCreate) << "deferred changes settle at endTick";
    entities.endTick();
    EXPECT_NE(entities.generation(), afterCreate);
    EXPECT_EQ(entities.names(), (std::vector<std::string>{"B"}));
    const std::uint64_t beforeClear = entities.generation();
    for (int i = 0; i < 2000; ++i)
        entities.create("P/Lamp", "L");
    entities.clear();
    EXPECT_EQ(entities.size(), 0u);
    EXPECT_NE(entities.generation(), beforeClear);
}

// The step's systems run in the documented order. The particles stage is the last: it simulates the
// scene's ParticleSystem components headless (no view, no GL), and a new load starts it empty.
TEST(Engine, TheParticlesStageSimulatesHeadlessAsTheLastSystem) {
    engine::Engine engine;
    core::Diagnostics d;
    ASSERT_TRUE(engine.loadProject(KAGE_SOURCE_DIR "/projects/SilenceOfNight",
                                   "Reference/scenes/RenderParticles.kscene", d))
        << d.toString();
    ASSERT_FALSE(engine.systems().empty());
    EXPECT_EQ(engine.systems().back()->name(), "particles");
    std::vector<std::string> order;
    for (const auto& system : engine.systems())
        order.push_back(std::string(system->name()));
    // input → gameplay (player, rules) → physics → triggers → AI → (audio) → particles.
    EXPECT_EQ(order, (std::vector<std::string>{"input", "player", "rules", "physics", "triggers",
                                               "ai", "particles"}));
    ASSERT_TRUE(engine.particles());
    EXPECT_EQ(engine.particles()->particleCount(), 0u);
    for (int i = 0; i < 60; ++i)
        engine.step();
    EXPECT_GT(engine.particles()->particleCount(), 50u);
}
