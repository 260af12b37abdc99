// Dynamic bodies on static meshes: resting contact, restitution, convex hulls, impulses, removal
// and refused descriptions.

#include "tests/physics/PhysicsTestSupport.h"

#include "runtime/geometry/Primitives.h"
#include "runtime/physics/PhysicsWorld.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace kage;
using namespace kage::physics;
using namespace kage::physics::test;

TEST(Bodies, BoxDroppedOnGroundMeshComesToRestOnIt) {
    PhysicsWorld world;
    addGround(world);
    const BodyId box = world.addBody({.shape = BodyShape::Box,
                                      .extents = {0.5f, 0.5f, 0.5f},
                                      .mass = 10.0f,
                                      .position = {0.3f, 3.0f, -0.2f}});
    ASSERT_TRUE(box);
    EXPECT_TRUE(world.isDynamic(box));
    float lowest = 3.0f;
    run(world, 240, [&](int) { lowest = std::min(lowest, world.position(box).y); });
    const glm::vec3 p = world.position(box);
    EXPECT_NEAR(p.y, 0.5f, 0.01f) << "the box rests with its bottom face on y = 0";
    // It lands at 7 m/s (12 cm per tick): Bullet lets it sink a few centimetres on impact.
    EXPECT_GT(lowest, 0.4f) << "it never sank through the ground";
    EXPECT_NEAR(p.x, 0.3f, 0.01f);
    EXPECT_NEAR(p.z, -0.2f, 0.01f);
    EXPECT_LT(glm::length(world.linearVelocity(box)), 0.01f);
    EXPECT_LT(glm::length(world.angularVelocity(box)), 0.01f);
    // Still upright: the up axis of the box is the world's.
    EXPECT_GT((world.rotation(box) * glm::vec3(0, 1, 0)).y, 0.999f);
}

namespace {

/** The highest the sphere's centre gets after its first touch of the ground. */
float bounceHeight(float restitution) {
    PhysicsWorld world;
    addGround(world, 1.0f);
    const BodyId ball = world.addBody({.shape = BodyShape::Sphere,
                                       .extents = {0.5f, 0.5f, 0.5f},
                                       .mass = 1.0f,
                                       .restitution = restitution,
                                       .position = {0, 3.0f, 0}});
    bool touched = false;
    float highest = 0.0f;
    run(world, 180, [&](int) {
        const glm::vec3 p = world.position(ball);
        if (p.y < 0.52f) touched = true;
        if (touched) highest = std::max(highest, p.y);
    });
    EXPECT_TRUE(touched);
    return highest;
}

} // namespace

TEST(Bodies, RestitutionMakesASphereBounceHigherThanADeadOne) {
    const float bouncy = bounceHeight(0.8f);
    const float dead = bounceHeight(0.0f);
    // Dropped from 2.5 m above its resting height: 0.8 keeps 0.64 of it, 1.6 m (less the
    // discretisation); a dead ball stays down.
    EXPECT_GT(bouncy, 0.5f + 1.2f);
    EXPECT_LT(dead, 0.55f);
}

TEST(Bodies, ConvexHullOfAMeshRestsOnItsLowestPoint) {
    PhysicsWorld world;
    addGround(world);
    const geometry::Mesh sphere = geometry::makeSphere(0.5f, 32, 16); // 482 points: reduced
    const BodyId hull = world.addBody({.shape = BodyShape::Mesh,
                                       .mesh = &sphere,
                                       .mass = 2.0f,
                                       .angularDamping = 0.3f,
                                       .position = {0, 2.0f, 0},
                                       .scale = {2, 2, 2}});
    ASSERT_TRUE(hull) << world.lastError();
    run(world, 300);
    EXPECT_NEAR(world.position(hull).y, 1.0f, 0.03f) << "a radius 1 ball (scaled) rests on y = 0";
}

TEST(Bodies, ImpulseSetsVelocityAndRemovedBodiesAreGone) {
    PhysicsWorld world({.gravity = {0, 0, 0}});
    const BodyId a = world.addBody({.shape = BodyShape::Sphere, .mass = 2.0f});
    world.applyImpulse(a, {4, 0, 0});
    EXPECT_FLOAT_EQ(world.linearVelocity(a).x, 2.0f); // 4 N·s / 2 kg
    run(world, 60);
    EXPECT_NEAR(world.position(a).x, 2.0f, 1e-4f);
    world.removeBody(a);
    EXPECT_FALSE(world.contains(a));
    EXPECT_FALSE(world.raycast({-5, 0, 0}, {5, 0, 0}).hit);
    const BodyId b = world.addBody({.shape = BodyShape::Sphere, .mass = 1.0f});
    EXPECT_NE(a, b) << "ids are not reused";
}

TEST(Bodies, BadDescriptionsAreRefusedWithAReason) {
    PhysicsWorld world;
    EXPECT_FALSE(world.addBody({.shape = BodyShape::Mesh, .mass = 0.0f}));
    EXPECT_NE(world.lastError().find("mesh"), std::string::npos);
    EXPECT_FALSE(world.addBody({.mass = -1.0f}));
    geometry::Mesh broken = geometry::makeBox();
    broken.indices[0] = 9999;
    EXPECT_FALSE(world.addBody({.shape = BodyShape::Mesh, .mesh = &broken, .mass = 0.0f}));
    EXPECT_NE(world.lastError().find("index"), std::string::npos);
}
