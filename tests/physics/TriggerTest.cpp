// Trigger volumes: enter and leave in the right ticks, in id order, for characters and bodies,
// including a body inside from the start and one that is removed.

#include "tests/physics/PhysicsTestSupport.h"

#include "runtime/physics/PhysicsWorld.h"

#include <gtest/gtest.h>

#include <vector>

using namespace kage;
using namespace kage::physics;
using namespace kage::physics::test;

namespace {

struct Logged {
    int tick;
    TriggerEvent event;
};

std::vector<Logged> collect(PhysicsWorld& world, int ticks) {
    std::vector<Logged> log;
    run(world, ticks, [&](int tick) {
        for (const TriggerEvent& e : world.triggerEvents())
            log.push_back({tick, e});
    });
    return log;
}

} // namespace

TEST(Triggers, CharacterWalkingThroughEntersAndLeavesInTheRightTicks) {
    PhysicsWorld world;
    addGround(world);
    const TriggerId gate = world.addTrigger({.extents = {1, 1, 1}, .position = {3, 1, 0}});
    const CharacterId ninja = world.addCharacter({}, {0.01f, 0, 0});
    world.moveCharacter(ninja, {3, 0, 0}, false); // 5 cm per tick
    const std::vector<Logged> log = collect(world, 120);
    // The capsule (radius 0.3) overlaps x 2..4 once its centre passes 1.7 and until it passes
    // 4.3: x = 0.01 + 0.05 t is 1.71 at t = 34 (1.66 at 33) and 4.31 at t = 86 (4.26 at 85).
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].tick, 34);
    EXPECT_EQ(log[0].event.kind, TriggerEventKind::Enter);
    EXPECT_EQ(log[0].event.trigger, gate);
    EXPECT_EQ(log[0].event.body, world.characterBody(ninja));
    EXPECT_EQ(log[1].tick, 86);
    EXPECT_EQ(log[1].event.kind, TriggerEventKind::Leave);
    EXPECT_EQ(log[1].event.body, world.characterBody(ninja));
    EXPECT_TRUE(world.overlaps(gate).empty());
}

TEST(Triggers, RotatedVolumeUsesItsRotation) {
    PhysicsWorld world;
    addGround(world);
    // A 4 x 2 x 0.2 slab turned 90° about y: it spans z -2..2 and x -0.1..0.1.
    world.addTrigger({.extents = {2, 1, 0.1f},
                      .position = {0, 1, 0},
                      .rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0))});
    const CharacterId a = world.addCharacter({}, {0.5f, 0, 1.5f}); // outside unless rotated
    const CharacterId b = world.addCharacter({}, {0.0f, 0, 1.5f}); // inside only if rotated
    const std::vector<Logged> log = collect(world, 2);
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0].event.body, world.characterBody(b));
    (void)a;
}

TEST(Triggers, BodyStartingInsideEntersOnTheFirstStepAndLeavesWhenRemoved) {
    PhysicsWorld world;
    addGround(world);
    const TriggerId room = world.addTrigger({.extents = {3, 2, 3}, .position = {0, 2, 0}});
    const TriggerId hall = world.addTrigger({.extents = {3, 2, 3}, .position = {0.5f, 2, 0}});
    const BodyId crate =
        world.addBody({.shape = BodyShape::Box, .mass = 5, .position = {0, 0.5f, 0}});
    const BodyId barrel =
        world.addBody({.shape = BodyShape::Sphere, .mass = 5, .position = {1, 0.5f, 0}});
    world.step(kTick);
    // Four enters in the first step, sorted by trigger then body.
    const std::vector<TriggerEvent> first = world.triggerEvents();
    ASSERT_EQ(first.size(), 4u);
    EXPECT_EQ(first[0].trigger, room);
    EXPECT_EQ(first[0].body, crate);
    EXPECT_EQ(first[1].trigger, room);
    EXPECT_EQ(first[1].body, barrel);
    EXPECT_EQ(first[2].trigger, hall);
    EXPECT_EQ(first[2].body, crate);
    EXPECT_EQ(first[3].trigger, hall);
    EXPECT_EQ(first[3].body, barrel);
    for (const TriggerEvent& e : first)
        EXPECT_EQ(e.kind, TriggerEventKind::Enter);
    world.step(kTick);
    EXPECT_TRUE(world.triggerEvents().empty()) << "staying inside is not an event";
    EXPECT_EQ(world.overlaps(room), (std::vector<BodyId>{crate, barrel}));
    // The static ground under both never counts.
    world.removeBody(crate);
    world.step(kTick);
    ASSERT_EQ(world.triggerEvents().size(), 2u);
    EXPECT_EQ(world.triggerEvents()[0].trigger, room);
    EXPECT_EQ(world.triggerEvents()[0].body, crate);
    EXPECT_EQ(world.triggerEvents()[0].kind, TriggerEventKind::Leave);
    EXPECT_EQ(world.triggerEvents()[1].trigger, hall);
}

TEST(Triggers, SleepingBodyStaysInsideAndDetectsMaskFilters) {
    PhysicsWorld world;
    addGround(world);
    const TriggerId guardsOnly = world.addTrigger(
        {.extents = {2, 2, 2}, .position = {0, 1, 0}, .detects = CollisionMask::Guard});
    world.addBody({.shape = BodyShape::Box, .mass = 5, .position = {0, 0.5f, 0}});
    const CharacterId guard = world.addCharacter({.group = CollisionGroup::Guard}, {1, 0, 1});
    world.addCharacter({}, {-1, 0, -1});                 // a player: not detected
    const std::vector<Logged> log = collect(world, 200); // the box falls asleep meanwhile
    ASSERT_EQ(log.size(), 1u);
    EXPECT_EQ(log[0].event.body, world.characterBody(guard));
    EXPECT_EQ(world.overlaps(guardsOnly), std::vector<BodyId>{world.characterBody(guard)});
}

TEST(Triggers, FallingBodyEntersWhenItReachesTheVolume) {
    PhysicsWorld world;
    addGround(world);
    world.addTrigger({.extents = {1, 0.5f, 1}, .position = {0, 0.5f, 0}}); // y 0..1
    const BodyId ball = world.addBody(
        {.shape = BodyShape::Sphere, .extents = {0.25f, 0, 0}, .mass = 1, .position = {0, 3, 0}});
    int entered = 0;
    float heightAtEnter = 0.0f;
    run(world, 120, [&](int tick) {
        for (const TriggerEvent& e : world.triggerEvents())
            if (e.kind == TriggerEventKind::Enter) {
                entered = tick;
                heightAtEnter = world.position(ball).y;
            }
    });
    ASSERT_GT(entered, 0);
    // Measured where the ball is after the step: its bottom (radius 0.25) just below y = 1, less
    // than one tick's fall (~0.1 m there) deep.
    EXPECT_LT(heightAtEnter, 1.25f);
    EXPECT_GT(heightAtEnter, 1.25f - 0.2f);
}
