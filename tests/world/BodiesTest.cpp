// gameplay::PhysicsSystem through the engine: bodies made from RigidBody components fall, rest,
// bounce by their restitution, follow edits of their Transform, and come and go with entities.

#include "WorldTestSupport.h"

#include "runtime/physics/Components.h"
#include "runtime/scene/EntityManager.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace kage {
namespace {

using test::WorldScene;

constexpr float kFloorTop = 0.0f;

TEST(PhysicsSystem, ADroppedCrateComesToRestOnTheFloor) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    ASSERT_TRUE(w.physics().bodyOf(w.entity("Crate")));
    ASSERT_TRUE(w.physics().world().isDynamic(w.physics().bodyOf(w.entity("Crate"))));
    EXPECT_FALSE(w.physics().world().isDynamic(w.physics().bodyOf(w.entity("Floor"))));
    EXPECT_FLOAT_EQ(w.position("Crate").y, 3.0f);
    w.steps(30); // half a second: falling, not there yet
    const glm::vec3 falling = w.position("Crate");
    EXPECT_LT(falling.y, 3.0f - 0.5f * 9.81f * 0.25f + 0.1f);
    EXPECT_GT(falling.y, 1.0f);
    w.steps(270); // 5 s in all
    const glm::vec3 rest = w.position("Crate");
    EXPECT_NEAR(rest.y, kFloorTop + 0.25f, 0.01f);
    EXPECT_NEAR(rest.x, 0.0f, 0.01f);
    EXPECT_NEAR(rest.z, 0.0f, 0.01f);
    const physics::BodyId crate = w.physics().bodyOf(w.entity("Crate"));
    EXPECT_LT(glm::length(w.physics().world().linearVelocity(crate)), 0.01f);
    // The Transform is the body's, rotation included.
    EXPECT_EQ(rest, w.physics().world().position(crate));
}

TEST(PhysicsSystem, RestitutionBouncesTheBallButNotTheCrate) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    // Ball: radius 0.2 onto the pad (top 0.1, restitution 1) from 2 m, restitution 0.8.
    float ballLowest = 10, ballHighAfterBounce = 0, crateLowest = 10, crateHighAfter = 0;
    for (int i = 0; i < 120; ++i) {
        w.steps(1);
        const float ball = w.position("Ball").y, crate = w.position("Crate").y;
        ballLowest = std::min(ballLowest, ball);
        if (ballLowest < 0.35f) ballHighAfterBounce = std::max(ballHighAfterBounce, ball);
        crateLowest = std::min(crateLowest, crate);
        if (crateLowest < 0.3f) crateHighAfter = std::max(crateHighAfter, crate);
    }
    EXPECT_LT(ballLowest, 0.35f);             // it reached the pad
    EXPECT_GT(ballHighAfterBounce, 1.0f);     // and came back up most of the way
    EXPECT_LT(crateHighAfter, 0.25f + 0.05f); // the dead crate stays down
}

TEST(PhysicsSystem, AnEditedTransformTeleportsTheBody) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.steps(240);
    ASSERT_NEAR(w.position("Crate").y, 0.25f, 0.01f);
    // The console, a command: moved and turned upright (it rests a hair off level).
    w.setPosition("Crate", {2, 3, -1});
    w.entity("Crate").component("Transform")->set("rotation", glm::quat(1, 0, 0, 0));
    w.steps(1);
    const glm::vec3 p = w.position("Crate");
    EXPECT_NEAR(p.x, 2.0f, 1e-3f);
    EXPECT_NEAR(p.z, -1.0f, 1e-3f);
    EXPECT_GT(p.y, 2.9f); // one tick of falling from 3 m
    EXPECT_LT(p.y, 3.0f);
    w.steps(240);
    EXPECT_NEAR(w.position("Crate").y, 0.25f, 0.01f);
    // Landing on one big floor triangle, a box skids a little (Bullet's box-triangle contacts).
    EXPECT_NEAR(w.position("Crate").x, 2.0f, 1.0f);
}

TEST(PhysicsSystem, TheWorldComponentsGravityIsFollowed) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    EXPECT_EQ(w.physics().world().settings().gravity, glm::vec3(0, -9.81f, 0));
    w.entity("priPhysics").component("World")->set("gravity", glm::vec3(0, 0, 0));
    w.steps(60);
    EXPECT_FLOAT_EQ(w.position("Crate").y, 3.0f); // weightless: it stays up
    EXPECT_EQ(w.physics().world().settings().gravity, glm::vec3(0, 0, 0));
}

TEST(PhysicsSystem, WithoutAWorldComponentTheProjectsGravitySettingApplies) {
    // A project of the tree's Base and Reference packages whose gravity is a third of Earth's.
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / "kage-world-tests" / "LowGravity";
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "LowGravity.kproject")
        << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<project name=\"LowGravity\" startScene=\"Reference/scenes/WorldFall.kscene\">\n"
           "    <packageFolder path=\"" KAGE_SOURCE_DIR "/packages\"/>\n"
           "    <package name=\"Base\"/>\n    <package name=\"Reference\"/>\n"
           "    <module name=\"ReferenceExample\"/>\n"
           "    <setting name=\"gravity\" value=\"0 -3 0\"/>\n</project>\n";
    engine::Engine engine;
    core::Diagnostics d;
    ASSERT_TRUE(engine.loadProject(folder.string(), "", d)) << d.toString();
    // With the scene's PhysicsWorld the component wins (its default is Earth's)...
    EXPECT_EQ(engine.physics()->world().settings().gravity, glm::vec3(0, -9.81f, 0));
    // ...without it, the project's setting.
    scene::SceneDescription scene = engine.scene();
    scene.primary.clear();
    ASSERT_TRUE(engine.loadScene(scene, d)) << d.toString();
    EXPECT_EQ(engine.physics()->world().settings().gravity, glm::vec3(0, -3, 0));
    for (int i = 0; i < 30; ++i)
        engine.step();
    const float y =
        engine.entities().find("Crate")->component("Transform")->value<glm::vec3>("position").y;
    EXPECT_NEAR(y, 3.0f - 0.5f * 3.0f * 0.25f, 0.05f); // half a second at 3 m/s²
}

TEST(PhysicsSystem, ADestroyedEntityLosesItsBody) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.steps(240);
    scene::Entity& crate = w.entity("Crate");
    const physics::BodyId body = w.physics().bodyOf(crate);
    ASSERT_TRUE(body);
    const glm::vec3 above{0, 2, 0}, below{0, -1, 0};
    physics::RayHit hit = w.physics().world().raycast(above, below);
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(hit.body, body);
    EXPECT_EQ(w.physics().entityOf(hit.body), &crate);
    EXPECT_NEAR(hit.point.y, 0.5f, 0.01f);

    w.engine.entities().destroy("Crate");
    // Gone from the entities: never handed out again, even before the next step.
    EXPECT_EQ(w.physics().entityOf(body), nullptr);
    w.steps(1);
    EXPECT_FALSE(w.physics().world().contains(body));
    hit = w.physics().world().raycast(above, below);
    ASSERT_TRUE(hit.hit);
    EXPECT_EQ(w.physics().entityOf(hit.body), &w.entity("Floor"));
    EXPECT_NEAR(hit.point.y, kFloorTop, 0.01f);
}

TEST(PhysicsSystem, AnEntityCreatedDuringPlayGetsItsBody) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.steps(10);
    scene::Entity& box = w.engine.entities().create("Base/PhysicsObject", "Spawned");
    box.component("Transform")->set("position", glm::vec3(-3, 2, 0));
    box.component("RigidBody")->set("extents", glm::vec3(0.1f));
    EXPECT_FALSE(w.physics().bodyOf(box));
    w.steps(1);
    const physics::BodyId body = w.physics().bodyOf(box);
    ASSERT_TRUE(body);
    EXPECT_EQ(w.physics().entityOf(body), &box);
    w.steps(240);
    EXPECT_NEAR(w.position("Spawned").y, kFloorTop + 0.1f, 0.01f);
}

TEST(PhysicsSystem, EditingTheShapeRemakesTheBody) {
    WorldScene w("WorldFall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.steps(240);
    ASSERT_NEAR(w.position("Crate").y, 0.25f, 0.01f);
    w.entity("Crate").component("RigidBody")->set("extents", glm::vec3(0.5f));
    w.steps(240);
    EXPECT_NEAR(w.position("Crate").y, 0.5f, 0.01f); // pushed out, resting on its new size
}

TEST(PhysicsSystem, AMeshBodyWithoutAMeshIsALocatedError) {
    engine::Engine engine;
    core::Diagnostics d;
    ASSERT_TRUE(engine.loadProject(std::string(KAGE_SOURCE_DIR) + "/projects/SilenceOfNight",
                                   "Reference/scenes/WorldFall.kscene", d));
    scene::SceneDescription scene = engine.scene();
    scene::SceneEntity* floor = nullptr;
    for (scene::SceneEntity& e : scene.entities)
        if (e.name == "Floor") floor = &e;
    ASSERT_TRUE(floor);
    floor->setOverride("Mesh", "mesh", "");
    core::Diagnostics refused;
    EXPECT_FALSE(engine.loadScene(scene, refused));
    const std::string text = refused.toString();
    EXPECT_NE(text.find("WorldFall.kscene:"), std::string::npos) << text;
    EXPECT_NE(text.find("`Floor.RigidBody`: shape `mesh` needs the entity's Mesh"),
              std::string::npos)
        << text;
}

} // namespace
} // namespace kage
