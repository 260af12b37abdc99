// The kinematic character controller: walls stop it, steps and ramps it climbs, walls that are too
// high or too steep it does not, it never tunnels, and it jumps and lands.

#include "tests/physics/PhysicsTestSupport.h"

#include "runtime/physics/PhysicsWorld.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace kage;
using namespace kage::physics;
using namespace kage::physics::test;

namespace {

constexpr float kRadius = 0.3f; // CharacterDesc's default
constexpr float kSkin = 0.01f;  // the gap the controller keeps (CharacterController.cpp)

glm::quat aboutZ(float degrees) {
    return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1));
}

/** A ramp rising towards +x at `degrees` whose top face meets the ground at x = 1. */
void addRamp(PhysicsWorld& world, float degrees) {
    const float a = glm::radians(degrees);
    const float length = 6.0f, thickness = 0.2f;
    // Centre of the top face half a length up the slope from the foot, then half a thickness in.
    const glm::vec3 top{1.0f + 0.5f * length * std::cos(a), 0.5f * length * std::sin(a), 0.0f};
    const glm::vec3 normal{-std::sin(a), std::cos(a), 0.0f};
    addBlock(world, {length, thickness, 4.0f}, top - normal * (0.5f * thickness), aboutZ(degrees));
}

} // namespace

TEST(Character, StandsOnTheGroundAndIsGrounded) {
    PhysicsWorld world;
    addGround(world);
    const CharacterId ninja = world.addCharacter({}, {0, 0.5f, 0});
    ASSERT_TRUE(ninja);
    run(world, 60);
    EXPECT_TRUE(world.grounded(ninja));
    EXPECT_NEAR(world.position(ninja).y, kSkin, 1e-3f);
    const glm::vec3 rest = world.position(ninja);
    run(world, 60);
    EXPECT_EQ(world.position(ninja), rest) << "standing still is exactly still";
}

TEST(Character, WalkingIntoAWallStopsAtTheWall) {
    PhysicsWorld world;
    addGround(world);
    addBlock(world, {0.2f, 2.0f, 6.0f}, {3.1f, 1.0f, 0}); // near face x = 3
    const CharacterId ninja = world.addCharacter({}, {0, 0, 0});
    world.moveCharacter(ninja, {4, 0, 0}, false);
    float furthest = 0.0f;
    run(world, 120, [&](int) { furthest = std::max(furthest, world.position(ninja).x); });
    EXPECT_LE(furthest, 3.0f - kRadius) << "never inside the wall";
    EXPECT_NEAR(world.position(ninja).x, 3.0f - kRadius - kSkin, 0.01f) << "but right at it";
    EXPECT_TRUE(world.grounded(ninja));
}

TEST(Character, SlidesAlongAWallItWalksIntoAtAnAngle) {
    PhysicsWorld world;
    addGround(world);
    addBlock(world, {0.2f, 2.0f, 20.0f}, {3.1f, 1.0f, 0});
    const CharacterId ninja = world.addCharacter({}, {2.5f, 0, 0});
    world.moveCharacter(ninja, {3, 0, 3}, false);
    run(world, 60);
    EXPECT_LE(world.position(ninja).x, 3.0f - kRadius);
    EXPECT_NEAR(world.position(ninja).z, 3.0f, 0.1f) << "the along-wall part of the motion stays";
}

TEST(Character, ClimbsAStepOf30cm) {
    PhysicsWorld world;
    addGround(world);
    addBlock(world, {6.0f, 0.3f, 6.0f}, {5.0f, 0.15f, 0}); // from x = 2, top y = 0.3
    const CharacterId ninja = world.addCharacter({}, {0, 0, 0});
    world.moveCharacter(ninja, {2, 0, 0}, false);
    run(world, 150); // 5 m
    const glm::vec3 p = world.position(ninja);
    EXPECT_GT(p.x, 4.5f);
    EXPECT_NEAR(p.y, 0.3f + kSkin, 0.005f);
    EXPECT_TRUE(world.grounded(ninja));
}

TEST(Character, DoesNotClimbABoxOf60cm) {
    PhysicsWorld world;
    addGround(world);
    addBlock(world, {6.0f, 0.6f, 6.0f}, {5.0f, 0.3f, 0});
    const CharacterId ninja = world.addCharacter({}, {0, 0, 0});
    world.moveCharacter(ninja, {2, 0, 0}, false);
    run(world, 150);
    const glm::vec3 p = world.position(ninja);
    EXPECT_NEAR(p.x, 2.0f - kRadius - kSkin, 0.01f);
    EXPECT_NEAR(p.y, kSkin, 0.005f);
    EXPECT_TRUE(world.grounded(ninja));
}

TEST(Character, WalksUpA30DegreeRamp) {
    PhysicsWorld world;
    addGround(world);
    addRamp(world, 30.0f);
    const CharacterId ninja = world.addCharacter({}, {-1, 0, 0});
    world.moveCharacter(ninja, {2, 0, 0}, false);
    run(world, 120); // 4 m: 3 m of it on the ramp
    const glm::vec3 p = world.position(ninja);
    EXPECT_NEAR(p.x, 3.0f, 0.02f) << "full speed up a walkable slope";
    // A sphere of radius r on a slope of angle a: its lowest point is r (1 / cos a - 1) above
    // the surface beneath its centre; the controller keeps the skin gap vertically.
    const float a = glm::radians(30.0f);
    const float surface = (p.x - 1.0f) * std::tan(a);
    EXPECT_NEAR(p.y, surface + kRadius / std::cos(a) - kRadius + kSkin, 0.005f);
    EXPECT_TRUE(world.grounded(ninja));
}

TEST(Character, RefusesA60DegreeSlope) {
    PhysicsWorld world;
    addGround(world);
    addRamp(world, 60.0f);
    const CharacterId ninja = world.addCharacter({}, {-1, 0, 0});
    world.moveCharacter(ninja, {2, 0, 0}, false);
    float highest = 0.0f;
    run(world, 180, [&](int) { highest = std::max(highest, world.position(ninja).y); });
    EXPECT_LT(highest, 0.2f) << "it does not get up the slope";
    EXPECT_LT(world.position(ninja).x, 1.0f);
}

TEST(Character, SlidesDownA60DegreeSlopeItLandsOn) {
    PhysicsWorld world;
    addGround(world);
    addRamp(world, 60.0f);
    const CharacterId ninja = world.addCharacter({}, {2.0f, 2.5f, 0}); // surface below: 1.73
    run(world, 180);
    const glm::vec3 p = world.position(ninja);
    EXPECT_LT(p.x, 1.0f) << "down at the foot of the slope";
    EXPECT_NEAR(p.y, kSkin, 0.005f);
    EXPECT_TRUE(world.grounded(ninja));
}

TEST(Character, DoesNotTunnelThroughA10cmWallAt40MetresPerSecond) {
    PhysicsWorld world;
    addGround(world);
    addBlock(world, {0.1f, 2.0f, 6.0f}, {5.05f, 1.0f, 0}); // x 5..5.1
    const CharacterId ninja = world.addCharacter({}, {0, 0, 0});
    world.moveCharacter(ninja, {40, 0, 0}, false); // 0.67 m per tick
    float furthest = 0.0f;
    run(world, 60, [&](int) { furthest = std::max(furthest, world.position(ninja).x); });
    EXPECT_LE(furthest, 5.0f - kRadius);
    EXPECT_NEAR(world.position(ninja).x, 5.0f - kRadius - kSkin, 0.01f);
    // And in the air, falling sideways into it at 80 m/s.
    world.setCharacterPosition(ninja, {0, 0.5f, 0});
    world.moveCharacter(ninja, {80, 0, 0}, false);
    furthest = 0.0f;
    run(world, 30, [&](int) { furthest = std::max(furthest, world.position(ninja).x); });
    EXPECT_LE(furthest, 5.0f - kRadius);
}

TEST(Character, JumpsAndLands) {
    PhysicsWorld world;
    addGround(world);
    const CharacterId ninja = world.addCharacter({.jumpSpeed = 5.0f}, {0, 0, 0});
    run(world, 5);
    ASSERT_TRUE(world.grounded(ninja));
    world.moveCharacter(ninja, {0, 0, 0}, true);
    float highest = 0.0f;
    int airborne = 0;
    run(world, 90, [&](int) {
        highest = std::max(highest, world.position(ninja).y);
        airborne += !world.grounded(ninja);
    });
    // v² / 2g = 1.274 m, a little less with the explicit integration at 60 Hz.
    EXPECT_NEAR(highest, 25.0f / (2.0f * 9.81f), 0.05f);
    EXPECT_NEAR(airborne, 61, 2) << "2 v / g = 1.02 s in the air";
    EXPECT_TRUE(world.grounded(ninja));
    EXPECT_NEAR(world.position(ninja).y, kSkin, 1e-3f);
}

TEST(Character, WalksDownStepsAndRampsWithoutLeavingTheGround) {
    PhysicsWorld world;
    addGround(world);
    addRamp(world, 20.0f);
    const CharacterId ninja = world.addCharacter({}, {5, 2, 0}); // above the ramp
    run(world, 60);
    ASSERT_TRUE(world.grounded(ninja));
    world.moveCharacter(ninja, {-2, 0, 0}, false);
    int airborne = 0;
    run(world, 150, [&](int) { airborne += !world.grounded(ninja); }); // 5 m: to x = 0
    EXPECT_EQ(airborne, 0);
    EXPECT_NEAR(world.position(ninja).y, kSkin, 0.005f) << "down on the flat ground";
}

TEST(Character, OtherCharactersBlockIt) {
    PhysicsWorld world;
    addGround(world);
    const CharacterId ninja = world.addCharacter({}, {0, 0, 0});
    const CharacterId guard = world.addCharacter({.group = CollisionGroup::Guard}, {2, 0, 0});
    world.moveCharacter(ninja, {3, 0, 0}, false);
    run(world, 60);
    EXPECT_LE(world.position(ninja).x, 2.0f - 2 * kRadius);
    EXPECT_NEAR(world.position(guard).x, 2.0f, 1e-6f) << "a character is not pushed";
}

TEST(Character, PushesDebrisItWalksInto) {
    PhysicsWorld world;
    addGround(world);
    const BodyId crate = world.addBody({.shape = BodyShape::Box,
                                        .extents = {0.2f, 0.2f, 0.2f},
                                        .mass = 2.0f,
                                        .group = CollisionGroup::Debris,
                                        .position = {1.5f, 0.2f, 0}});
    const CharacterId ninja = world.addCharacter({}, {0, 0, 0});
    world.moveCharacter(ninja, {2, 0, 0}, false);
    run(world, 90); // 3 m
    EXPECT_NEAR(world.position(ninja).x, 3.0f, 0.02f) << "debris does not block it";
    EXPECT_GT(world.position(crate).x, 2.0f) << "the capsule shoved the crate ahead";
}
