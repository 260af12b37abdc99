#pragma once

// Small worlds the physics tests share: a flat static ground mesh whose top is y = 0, walls and
// blocks as static meshes, and a loop that steps a world at 60 Hz.

#include "runtime/geometry/Primitives.h"
#include "runtime/physics/PhysicsWorld.h"

#include <glm/gtc/quaternion.hpp>

#include <functional>

namespace kage::physics::test {

inline constexpr float kTick = 1.0f / 60.0f;

/** A static box mesh of full size `size` whose centre is `centre`. */
inline BodyId addBlock(PhysicsWorld& world, glm::vec3 size, glm::vec3 centre,
                       glm::quat rotation = glm::quat(1, 0, 0, 0), float restitution = 0.0f) {
    static const geometry::Mesh unitBox = geometry::makeBox({1, 1, 1});
    return world.addBody({.shape = BodyShape::Mesh,
                          .mesh = &unitBox,
                          .mass = 0.0f,
                          .restitution = restitution,
                          .position = centre,
                          .rotation = rotation,
                          .scale = size});
}

/** 40 x 40 m of ground, top face at y = 0. */
inline BodyId addGround(PhysicsWorld& world, float restitution = 0.0f) {
    return addBlock(world, {40, 1, 40}, {0, -0.5f, 0}, glm::quat(1, 0, 0, 0), restitution);
}

/** Steps `ticks` times at 60 Hz, calling `each(tick)` (1-based) after every step. */
inline void run(PhysicsWorld& world, int ticks, const std::function<void(int)>& each = {}) {
    for (int t = 1; t <= ticks; ++t) {
        world.step(kTick);
        if (each) each(t);
    }
}

} // namespace kage::physics::test
