// gameplay::FollowCamera on WorldWall.kscene: behind the player's head, pulled in by the wall
// (near face z = -4.7), never by the trigger volume at z = 1.5..2.5.

#include "WorldTestSupport.h"

#include "runtime/gameplay/FollowCamera.h"
#include "runtime/scene/EntityManager.h"

#include <cmath>

namespace kage {
namespace {

using test::WorldScene;

constexpr float kWallFace = -4.7f;

TEST(FollowCamera, SitsBehindAndAboveTheHeadThroughATriggerVolume) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.steps(5);
    gameplay::FollowCamera camera;
    // Yaw 0 faces −Z: the camera is behind, towards +Z, through the Doorway volume.
    const gameplay::CameraPose pose = camera.pose(w.physics(), w.entity("Player"), 0, 0);
    const glm::vec3 feet = w.position("Player");
    EXPECT_NEAR(pose.target.y, feet.y + 1.8f - camera.headBelowTop, 1e-4f);
    EXPECT_FALSE(pose.pulledIn);
    EXPECT_NEAR(pose.eye.z, feet.z + camera.distance, 1e-4f);
    EXPECT_NEAR(pose.eye.y, pose.target.y + camera.height, 1e-4f);
    EXPECT_NEAR(pose.eye.x, feet.x, 1e-4f);
    // Yaw 90 faces +X: the camera is towards −X; pitch up lowers it behind.
    const gameplay::CameraPose side = camera.pose(w.physics(), w.entity("Player"), 90, 30);
    EXPECT_NEAR(side.eye.x, feet.x - camera.distance * std::cos(glm::radians(30.0f)), 1e-4f);
    EXPECT_LT(side.eye.y, pose.eye.y);
}

TEST(FollowCamera, PullsInInFrontOfAWallAndNeverEntersIt) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    w.setPosition("Player", {0, 0, -3.5f}); // back to the wall, 1.2 m from it
    w.steps(5);
    gameplay::FollowCamera camera;
    // Yaw 180 faces +Z: the desired eye is 3 m towards −Z, behind the wall's face.
    const gameplay::CameraPose pose = camera.pose(w.physics(), w.entity("Player"), 180, 0);
    EXPECT_TRUE(pose.pulledIn);
    EXPECT_GT(pose.eye.z, kWallFace + camera.radius - 0.01f); // in front of the face
    EXPECT_LT(pose.eye.z, kWallFace + camera.radius + 0.05f); // as far back as it can be
    EXPECT_LT(pose.distance, camera.distance);
    // Nothing solid between the eye and the head, and the eye is not inside anything.
    const physics::QueryFilter world{.mask = physics::CollisionMask::World};
    EXPECT_FALSE(w.physics().world().raycast(pose.target, pose.eye, world).hit);
    EXPECT_FALSE(
        w.physics().world().raycast(pose.eye + glm::vec3(0, 0, 0.1f), pose.eye, world).hit);
}

TEST(FollowCamera, FollowsWhatTheCameraComponentReferences) {
    WorldScene w("WorldWall");
    ASSERT_TRUE(w.loaded) << w.diagnostics;
    scene::EntityManager& entities = w.engine.entities();
    // No camera: the player.
    EXPECT_EQ(gameplay::FollowCamera::subject(entities, nullptr), &w.entity("Player"));
    scene::Entity& cam = entities.create("Base/Camera", "Cam");
    EXPECT_EQ(gameplay::FollowCamera::subject(entities, &cam), &w.entity("Player"));
    cam.component("Camera")->set("follow", core::ComponentRef{"Wall", "Transform"});
    EXPECT_EQ(gameplay::FollowCamera::subject(entities, &cam), &w.entity("Wall"));
    // Following an entity without a character: its Transform and the default head height.
    gameplay::FollowCamera camera;
    const gameplay::CameraPose pose = camera.pose(w.physics(), w.entity("Wall"), 0, 0);
    EXPECT_NEAR(pose.target.y, camera.headHeight, 1e-4f);
    EXPECT_NEAR(pose.target.z, -5.0f, 1e-4f);
}

} // namespace
} // namespace kage
