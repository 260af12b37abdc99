// The player controller through the engine: Session actions drive the Walker's character in
// WorldWall.kscene (floor top y = 0, wall face z = -4.7, a trigger volume at z = 1.5..2.5).

#include "WorldTestSupport.h"

#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/physics/Components.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>

namespace kage {
namespace {

using test::WorldScene;

constexpr float kWallFace = -4.7f;
constexpr float kRadius = 0.3f; // the Character's default
constexpr int kTwoSeconds = 120;

const gameplay::PlayerSystem& playerSystem(const engine::Engine& engine) {
    for (const auto& system : engine.systems())
        if (auto* p = dynamic_cast<const gameplay::PlayerSystem*>(system.get())) return *p;
    throw std::runtime_error("no player system");
}

/** Walks with the given buttons held for two seconds from the origin; returns where it ended. */
glm::vec3 moveTwoSeconds(float yaw, const char* button) {
    WorldScene w("WorldWall");
    EXPECT_TRUE(w.loaded) << w.diagnostics;
    w.steps(5); // stand on the floor first
    const glm::vec3 start = w.position("Player");
    w.look(yaw);
    w.action("MoveForward", 1);
    if (button) w.action(button, 1);
    w.steps(kTwoSeconds);
    return w.position("Player") - start;
}

TEST(PlayerController, TheEngineFindsThePlayerAndItsCapsule) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    EXPECT_TRUE(w.engine.playerState().present);
    EXPECT_EQ(w.engine.playerState().name, "Player");
    scene::Entity& player = w.entity("Player");
    ASSERT_TRUE(player.find<gameplay::PlayerController>());
    EXPECT_FLOAT_EQ(player.find<gameplay::PlayerController>()->walkSpeed, 1.5f);
    ASSERT_TRUE(w.physics().characterOf(player));
    EXPECT_EQ(w.physics().entityOf(w.physics().bodyOf(player)), &player);
    w.steps(10);
    EXPECT_TRUE(w.physics().world().grounded(w.physics().characterOf(player)));
    EXPECT_NEAR(w.position("Player").y, 0.0f, 0.02f); // standing on the floor, not falling
    EXPECT_EQ(playerSystem(w.engine).motion().gait, gameplay::Gait::Idle);
}

TEST(PlayerController, WalkingTwoSecondsCoversThreeMetresThroughATrigger) {
    // yaw 180 faces +Z: through the Doorway trigger volume, which must not block.
    const glm::vec3 moved = moveTwoSeconds(180, nullptr);
    EXPECT_NEAR(moved.z, 3.0f, 0.05f);
    EXPECT_NEAR(moved.x, 0.0f, 0.01f);
    EXPECT_NEAR(moved.y, 0.0f, 0.01f);
}

TEST(PlayerController, RunningIsFasterAndSneakingAndCrouchingSlower) {
    const glm::vec3 run = moveTwoSeconds(90, "Run"); // yaw 90 faces +X
    EXPECT_NEAR(run.x, 8.0f, 0.1f);
    EXPECT_NEAR(run.z, 0.0f, 0.01f);
    const glm::vec3 sneak = moveTwoSeconds(90, "Sneak");
    EXPECT_NEAR(sneak.x, 1.6f, 0.05f);
    const glm::vec3 crouch = moveTwoSeconds(90, "Crouch");
    EXPECT_NEAR(crouch.x, 2.0f, 0.05f);
    const glm::vec3 walk = moveTwoSeconds(90, nullptr);
    EXPECT_GT(run.x, walk.x);
    EXPECT_LT(sneak.x, walk.x);
}

TEST(PlayerController, GaitSpeedAndFacingFollowTheInput) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.look(90);
    w.action("MoveForward", 1);
    w.action("MoveRight", 1); // diagonal: still walking speed, not √2 of it
    w.action("Run", 1);
    w.steps(1);
    const gameplay::PlayerMotion& m = playerSystem(w.engine).motion();
    EXPECT_EQ(m.gait, gameplay::Gait::Run);
    EXPECT_EQ(gameplay::gaitName(m.gait), "run");
    EXPECT_FLOAT_EQ(m.speed, 4.0f);
    w.action("Run", 0);
    w.action("Sneak", 1);
    w.steps(1);
    EXPECT_EQ(playerSystem(w.engine).motion().gait, gameplay::Gait::Sneak);
    EXPECT_FLOAT_EQ(playerSystem(w.engine).motion().speed, 0.8f);
    // The Transform faces the yaw: its −Z forward turned to +X.
    const glm::quat q = w.entity("Player").component("Transform")->value<glm::quat>("rotation");
    const glm::vec3 forward = q * glm::vec3(0, 0, -1);
    EXPECT_NEAR(forward.x, 1.0f, 1e-5f);
    EXPECT_NEAR(forward.z, 0.0f, 1e-5f);
    // Forward +X and right +Z at yaw 90: the diagonal moves both ways alike.
    const glm::vec3 start = w.position("Player");
    w.steps(60);
    const glm::vec3 moved = w.position("Player") - start;
    EXPECT_NEAR(moved.x, moved.z, 0.01f);
    EXPECT_NEAR(glm::length(glm::vec2(moved.x, moved.z)), 0.8f, 0.03f);
    w.action("MoveForward", 0);
    w.action("MoveRight", 0);
    w.steps(1);
    EXPECT_EQ(playerSystem(w.engine).motion().gait, gameplay::Gait::Idle);
}

TEST(PlayerController, AWallStopsTheRunningPlayer) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.look(0); // −Z, towards the wall 4.7 m away
    w.action("MoveForward", 1);
    w.action("Run", 1);
    float nearest = 0;
    for (int i = 0; i < 3 * 60; ++i) { // 12 m of running
        w.steps(1);
        nearest = std::min(nearest, w.position("Player").z);
    }
    EXPECT_GE(nearest, kWallFace + kRadius - 0.005f);
    EXPECT_LT(w.position("Player").z, kWallFace + kRadius + 0.05f); // it got there
    EXPECT_NEAR(w.position("Player").x, 0.0f, 0.01f);
}

TEST(PlayerController, JumpingLeavesTheGroundAndLandsOncePerPress) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.steps(10);
    const physics::CharacterId c = w.physics().characterOf(w.entity("Player"));
    ASSERT_TRUE(w.physics().world().grounded(c));
    w.action("Jump", 1); // held for three seconds: one jump
    float highest = 0;
    int takeoffs = 0;
    bool wasGrounded = true;
    for (int i = 0; i < 180; ++i) {
        w.steps(1);
        highest = std::max(highest, w.position("Player").y);
        const bool grounded = w.physics().world().grounded(c);
        takeoffs += wasGrounded && !grounded;
        wasGrounded = grounded;
    }
    EXPECT_EQ(takeoffs, 1);
    EXPECT_GT(highest, 1.0f); // 5 m/s up: about 1.27 m
    EXPECT_LT(highest, 1.5f);
    EXPECT_TRUE(w.physics().world().grounded(c));
    EXPECT_NEAR(w.position("Player").y, 0.0f, 0.02f);
    // Released and pressed again: a second jump.
    w.action("Jump", 0);
    w.steps(1);
    w.action("Jump", 1);
    w.steps(10);
    EXPECT_GT(w.position("Player").y, 0.3f);
}

TEST(PlayerController, NoJumpWhenTheControllerCannot) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.entity("Player").find<gameplay::PlayerController>()->set("canJump", false);
    w.steps(10);
    w.action("Jump", 1);
    w.steps(30);
    EXPECT_NEAR(w.position("Player").y, 0.0f, 0.02f);
}

} // namespace
} // namespace kage
