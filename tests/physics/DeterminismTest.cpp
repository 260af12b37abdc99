// Two runs of the same calls give bit-identical results: positions, rotations, character feet
// and trigger events, compared with ==, not a tolerance.

#include "tests/physics/PhysicsTestSupport.h"

#include "runtime/geometry/Primitives.h"
#include "runtime/physics/PhysicsWorld.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace kage;
using namespace kage::physics;
using namespace kage::physics::test;

namespace {

struct Trace {
    std::vector<float> numbers;
    std::vector<std::uint32_t> events;
};

void record(Trace& trace, const glm::vec3& v) {
    trace.numbers.insert(trace.numbers.end(), {v.x, v.y, v.z});
}

/** A pile of boxes, balls and hulls falling onto a ramp and steps, two characters walking
 *  circles through a trigger and jumping; everything recorded every tick. */
Trace simulate(int substeps) {
    PhysicsWorld world({.substeps = substeps});
    addGround(world);
    addBlock(world, {4, 0.3f, 4}, {4, 0.15f, 0});
    addBlock(world, {6, 0.2f, 4}, {-4, 0.8f, 0},
             glm::angleAxis(glm::radians(20.0f), glm::vec3(0, 0, 1)));
    const TriggerId trigger = world.addTrigger({.extents = {2, 1, 2}, .position = {0, 1, 3}});
    const geometry::Mesh rock = geometry::makeSphere(0.3f, 8, 5);
    std::vector<BodyId> bodies;
    for (int i = 0; i < 30; ++i) {
        const float fi = static_cast<float>(i);
        const BodyShape shape = i % 3 == 0   ? BodyShape::Box
                                : i % 3 == 1 ? BodyShape::Sphere
                                             : BodyShape::Mesh;
        bodies.push_back(world.addBody(
            {.shape = shape,
             .extents = {0.3f, 0.3f, 0.3f},
             .mesh = &rock,
             .mass = 1.0f + fi * 0.1f,
             .restitution = 0.2f,
             .group = CollisionGroup::Debris,
             .position = {std::sin(fi) * 2.0f, 2.0f + fi * 0.4f, std::cos(fi) * 2.0f}}));
    }
    const CharacterId a = world.addCharacter({}, {0, 0, 5});
    const CharacterId b = world.addCharacter({.group = CollisionGroup::Guard}, {2, 0, -5});
    Trace trace;
    for (int tick = 0; tick < 400; ++tick) {
        const float t = static_cast<float>(tick) * kTick;
        world.moveCharacter(a, {3.0f * std::cos(t), 0, -3.0f * std::sin(t)}, tick % 90 == 45);
        world.moveCharacter(b, {-2.0f * std::sin(t), 0, 2.0f * std::cos(t)}, false);
        if (tick == 100) world.applyImpulse(bodies[3], {5, 5, 0});
        world.step(kTick);
        for (BodyId body : bodies) {
            record(trace, world.position(body));
            const glm::quat q = world.rotation(body);
            trace.numbers.insert(trace.numbers.end(), {q.x, q.y, q.z, q.w});
        }
        record(trace, world.position(a));
        record(trace, world.position(b));
        for (const TriggerEvent& e : world.triggerEvents())
            trace.events.insert(trace.events.end(),
                                {static_cast<std::uint32_t>(tick), e.trigger.value, e.body.value,
                                 static_cast<std::uint32_t>(e.kind)});
    }
    (void)trigger;
    return trace;
}

} // namespace

TEST(Determinism, TwoIdenticalRunsAreBitIdentical) {
    for (int substeps : {1, 3}) {
        const Trace first = simulate(substeps);
        const Trace second = simulate(substeps);
        ASSERT_EQ(first.numbers.size(), second.numbers.size());
        EXPECT_EQ(std::memcmp(first.numbers.data(), second.numbers.data(),
                              first.numbers.size() * sizeof(float)),
                  0)
            << "substeps " << substeps;
        EXPECT_EQ(first.events, second.events);
        EXPECT_FALSE(first.events.empty()) << "the characters do cross the trigger";
    }
}

TEST(Determinism, SubstepsChangeTheResultButNotItsSoundness) {
    const Trace one = simulate(1);
    const Trace three = simulate(3);
    EXPECT_NE(one.numbers, three.numbers) << "three sub-steps are three real steps";
    for (float v : three.numbers)
        ASSERT_TRUE(std::isfinite(v));
}
