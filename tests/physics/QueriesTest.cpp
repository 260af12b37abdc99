// Rays and sweeps: they never stop at a trigger volume, skip the caster, and honour masks.

#include "tests/physics/PhysicsTestSupport.h"

#include "runtime/physics/PhysicsWorld.h"

#include <gtest/gtest.h>

#include <vector>

using namespace kage;
using namespace kage::physics;
using namespace kage::physics::test;

namespace {

/** A wall whose near face is x = 5, a trigger volume in front of it (x 2..4) and a guard body
 *  (a dynamic capsule) standing at x = 1. Gravity off so nothing moves. */
struct Corridor {
    PhysicsWorld world{{.gravity = {0, 0, 0}}};
    BodyId wall = addBlock(world, {1, 4, 4}, {5.5f, 0, 0});
    TriggerId trigger = world.addTrigger({.extents = {1, 2, 2}, .position = {3, 0, 0}});
    BodyId guard = world.addBody({.shape = BodyShape::Capsule,
                                  .extents = {0.3f, 0.9f, 0},
                                  .mass = 80,
                                  .group = CollisionGroup::Guard,
                                  .position = {1, 0, 0}});
};

} // namespace

TEST(Queries, RayThroughATriggerVolumeHitsTheWallBehindIt) {
    Corridor c;
    // Even with a mask that names the trigger group: triggers are not query targets.
    for (std::uint32_t mask : {CollisionMask::World, CollisionMask::All}) {
        const RayHit hit = c.world.raycast({1.5f, 0.5f, 0}, {10, 0.5f, 0}, {.mask = mask});
        ASSERT_TRUE(hit.hit);
        EXPECT_EQ(hit.body, c.wall);
        EXPECT_NEAR(hit.point.x, 5.0f, 1e-4f);
        EXPECT_NEAR(hit.normal.x, -1.0f, 1e-4f);
        EXPECT_NEAR(hit.fraction, 3.5f / 8.5f, 1e-5f);
    }
    const SweepHit sphere = c.world.sweepSphere(0.25f, {1.5f, 0.5f, 0}, {10, 0.5f, 0});
    ASSERT_TRUE(sphere.hit);
    EXPECT_EQ(sphere.body, c.wall);
    EXPECT_NEAR(sphere.centre.x, 4.75f, 1e-3f);
    const SweepHit capsule = c.world.sweepCapsule(0.3f, 1.8f, {1.5f, 0.5f, 0}, {10, 0.5f, 0});
    ASSERT_TRUE(capsule.hit);
    EXPECT_EQ(capsule.body, c.wall);
    EXPECT_NEAR(capsule.centre.x, 4.7f, 1e-3f);
}

TEST(Queries, RayIgnoresTheCasterBody) {
    Corridor c;
    // From inside the guard's capsule outwards: without `ignore` the guard is hit first.
    const RayHit first = c.world.raycast({0, 0, 0}, {10, 0, 0});
    ASSERT_TRUE(first.hit);
    EXPECT_EQ(first.body, c.guard);
    const RayHit past = c.world.raycast({0, 0, 0}, {10, 0, 0}, {.ignore = c.guard});
    ASSERT_TRUE(past.hit);
    EXPECT_EQ(past.body, c.wall);
    const SweepHit sweep = c.world.sweepSphere(0.2f, {0, 0, 0}, {10, 0, 0}, {.ignore = c.guard});
    ASSERT_TRUE(sweep.hit);
    EXPECT_EQ(sweep.body, c.wall);
}

TEST(Queries, MaskWorldIgnoresAGuardBody) {
    Corridor c;
    const RayHit world = c.world.raycast({-2, 0, 0}, {10, 0, 0}, {.mask = CollisionMask::World});
    ASSERT_TRUE(world.hit);
    EXPECT_EQ(world.body, c.wall);
    const RayHit guards = c.world.raycast({-2, 0, 0}, {10, 0, 0}, {.mask = CollisionMask::Guard});
    ASSERT_TRUE(guards.hit);
    EXPECT_EQ(guards.body, c.guard);
    EXPECT_NEAR(guards.point.x, 0.7f, 5e-3f); // rays against convex shapes iterate to ~3 mm
    const SweepHit sphere =
        c.world.sweepSphere(0.2f, {-2, 0, 0}, {10, 0, 0}, {.mask = CollisionMask::Guard});
    ASSERT_TRUE(sphere.hit);
    EXPECT_NEAR(sphere.normal.x, -1.0f, 1e-3f) << "out of the guard, against the sweep";
    EXPECT_NEAR(sphere.centre.x, 0.5f, 5e-3f);
    EXPECT_FALSE(c.world.raycast({-2, 0, 0}, {10, 0, 0}, {.mask = CollisionMask::Debris}).hit);
}

TEST(Queries, RaycastAllListsEveryBodyNearestFirstAndNoTrigger) {
    Corridor c;
    const std::vector<RayHit> hits = c.world.raycastAll({-2, 0, 0}, {20, 0, 0});
    ASSERT_GE(hits.size(), 2u);
    EXPECT_EQ(hits.front().body, c.guard);
    for (std::size_t i = 1; i < hits.size(); ++i)
        EXPECT_LE(hits[i - 1].fraction, hits[i].fraction);
    bool wall = false;
    for (const RayHit& h : hits)
        wall = wall || h.body == c.wall;
    EXPECT_TRUE(wall);
}

TEST(Queries, BatchGivesTheSameHitsAsSingleRays) {
    Corridor c;
    std::vector<Ray> rays;
    for (int i = 0; i < 20; ++i) {
        const float y = -2.6f + 0.25f * static_cast<float>(i); // -2.6 .. 2.15
        const std::uint32_t mask = i % 2 ? CollisionMask::World : CollisionMask::Solid;
        rays.push_back({{-2, y, 0.1f}, {10, y, 0.1f}, {.mask = mask}});
    }
    std::vector<RayHit> hits(rays.size());
    c.world.raycastBatch(rays, hits);
    int missed = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const RayHit one = c.world.raycast(rays[i].from, rays[i].to, rays[i].filter);
        EXPECT_EQ(hits[i].hit, one.hit);
        EXPECT_EQ(hits[i].body, one.body);
        EXPECT_EQ(hits[i].fraction, one.fraction);
        missed += !one.hit;
    }
    EXPECT_EQ(missed, 4) << "the wall spans y -2..2: the rays at -2.6, -2.35, -2.1, 2.15 miss";
}
