#pragma once

#include <glm/vec3.hpp>

#include <compare>
#include <cstdint>

namespace kage::physics {

/** A collision object in a PhysicsWorld: a static mesh or box, a dynamic body, or the capsule of
 *  a character controller. Ids are small, start at 1 and are never reused within one world (so a
 *  stale id never names a newer body); 0 is "no body". */
struct BodyId {
    std::uint32_t value = 0;
    explicit operator bool() const { return value != 0; }
    auto operator<=>(const BodyId&) const = default;
};

/** A trigger volume (a ghost box that reports who is inside). Same rules as BodyId. */
struct TriggerId {
    std::uint32_t value = 0;
    explicit operator bool() const { return value != 0; }
    auto operator<=>(const TriggerId&) const = default;
};

/** A kinematic character controller. Same rules as BodyId; its capsule has a BodyId of its own
 *  (PhysicsWorld::characterBody), which is what rays, sweeps and trigger events report. */
struct CharacterId {
    std::uint32_t value = 0;
    explicit operator bool() const { return value != 0; }
    auto operator<=>(const CharacterId&) const = default;
};

/** What a collision object is, for collision masks: the RigidBody component's collisionGroup
 *  (world, player, guard, debris, pickup) plus trigger, which only trigger volumes have. */
enum class CollisionGroup : std::uint8_t { World, Player, Guard, Debris, Pickup, Trigger };

/** Bit sets of CollisionGroups. A body's `collidesWith` mask and the group of the other object
 *  must agree both ways for two bodies to touch (Bullet's rule); a query's mask selects the
 *  groups it can hit. */
struct CollisionMask {
    static constexpr std::uint32_t World = 1u << 0;
    static constexpr std::uint32_t Player = 1u << 1;
    static constexpr std::uint32_t Guard = 1u << 2;
    static constexpr std::uint32_t Debris = 1u << 3;
    static constexpr std::uint32_t Pickup = 1u << 4;
    static constexpr std::uint32_t Trigger = 1u << 5;
    /** Everything a query can hit: every group but Trigger. */
    static constexpr std::uint32_t Solid = World | Player | Guard | Debris | Pickup;
    static constexpr std::uint32_t All = Solid | Trigger;

    static constexpr std::uint32_t of(CollisionGroup group) {
        return 1u << static_cast<unsigned>(group);
    }
};

/**
 * What a ray or sweep may hit: the groups in `mask`, never `ignore` (the caster: the player's
 * own capsule for the follow camera, the guard's for its sight line) and never a trigger volume.
 * Triggers are not collision objects for queries at all: the Trigger bit of `mask` is ignored,
 * so a camera ray cannot stop at a trigger whatever mask it is given (the thesis's camera bug,
 * chapter 6.7.1).
 *
 * \code
 * // The follow camera: only the static world pulls it in, never the player or a trigger.
 * QueryFilter camera{.mask = CollisionMask::World, .ignore = world.characterBody(player)};
 * RayHit wall = world.raycast(head, desiredEye, camera);
 * glm::vec3 eye = wall.hit ? wall.point + 0.2f * wall.normal : desiredEye;
 * \endcode
 */
struct QueryFilter {
    std::uint32_t mask = CollisionMask::Solid;
    BodyId ignore{};
};

/** The result of a ray. `hit == false`: the ray reached its end (the other fields are unset). */
struct RayHit {
    bool hit = false;
    BodyId body{};
    glm::vec3 point{0.0f};  // world space, metres
    glm::vec3 normal{0.0f}; // unit, out of the surface that was hit
    float fraction = 1.0f;  // along from..to, 0..1
};

/** One ray of a batch: from, to (world space, metres) and its filter. */
struct Ray {
    glm::vec3 from{0.0f};
    glm::vec3 to{0.0f};
    QueryFilter filter{};
};

/** The result of a convex sweep. `hit == false`: the shape reached `to` untouched. `point` is
 *  the contact point, `centre` where the shape's centre was when it touched. */
struct SweepHit {
    bool hit = false;
    BodyId body{};
    glm::vec3 point{0.0f};
    glm::vec3 normal{0.0f};
    glm::vec3 centre{0.0f};
    float fraction = 1.0f;
};

} // namespace kage::physics
