#pragma once

#include "runtime/physics/Collision.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace kage::geometry {
struct Mesh;
}

namespace kage::physics {

/** The PhysicsWorld component: gravity and how many fixed sub-steps one step() is cut into. */
struct WorldSettings {
    glm::vec3 gravity{0.0f, -9.81f, 0.0f}; // m/s²
    int substeps = 1;                      // 1..16, each dt / substeps long
    int solverIterations = 10;             // sequential impulse iterations per sub-step
};

/** A body's collision shape, as the RigidBody component names it. */
enum class BodyShape : std::uint8_t {
    Box,     // extents = half-size
    Sphere,  // extents.x = radius
    Capsule, // along the body's y: extents.x = radius, extents.y = half the total height
    Mesh,    // `mesh`: a triangle mesh (BVH) when static, its convex hull when dynamic
};

/**
 * One body, mirroring the RigidBody component plus the entity's Transform. Mass 0 makes the body
 * static (it never moves, costs nothing while nothing touches it); mass > 0 dynamic, with the
 * body origin as its centre of mass (a cut piece should be re-centred on CutPiece::centerOfMass).
 *
 * `scale` is baked into the shape (a mesh's vertices, a box's extents, a sphere's radius by
 * max(scale)), so a scaled entity collides the size it is drawn.
 */
struct BodyDesc {
    BodyShape shape = BodyShape::Box;
    glm::vec3 extents{0.5f, 0.5f, 0.5f};
    /** With shape Mesh: positions and indices are copied, the mesh need not outlive the call. */
    const geometry::Mesh* mesh = nullptr;
    float mass = 1.0f;        // kg; 0 = static
    float friction = 0.5f;    // Coulomb coefficient
    float restitution = 0.0f; // 0 dead .. 1 bounces back as high (combined by product)
    float linearDamping = 0.0f;
    float angularDamping = 0.0f;
    CollisionGroup group = CollisionGroup::World;
    std::uint32_t collidesWith = CollisionMask::All;
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

/** A TriggerVolume: a box of half-size `extents`, rotated by the transform, that notices the
 *  bodies and characters of the groups in `detects` (static bodies are never reported). */
struct TriggerDesc {
    glm::vec3 extents{1.0f, 1.0f, 1.0f};
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    std::uint32_t detects = CollisionMask::Solid;
};

/**
 * A kinematic character: an upright capsule whose feet are its position.
 *
 * * `radius`, `height` (total, feet to top of head; at least 2 * radius), metres.
 * * `stepHeight`: ledges up to this high are climbed while walking (a 0.3 m stair with the
 *   default; a 0.6 m box stops the character).
 * * `maxSlopeDegrees`: ground steeper than this is a wall: the character neither walks up it
 *   nor stands on it (it slides down).
 * * `jumpSpeed`: upward speed a jump starts with, m/s. `gravityScale` times the world's gravity
 *   pulls it down while it is not grounded.
 * * `collidesWith`: what blocks it. By default the static world and other characters, not
 *   debris or pickups: those are pushed out of the way by the capsule (it is a kinematic body
 *   to the simulation), never climbed over.
 *
 * \code
 * CharacterId guard = world.addCharacter({.radius = 0.35f, .group = CollisionGroup::Guard}, spawn);
 * world.moveCharacter(guard, 1.5f * walkDirection, false); // walk speed, m/s
 * world.step(dt);
 * entity.position = world.position(guard);                  // the feet
 * \endcode
 */
struct CharacterDesc {
    float radius = 0.3f;
    float height = 1.8f;
    float stepHeight = 0.35f;
    float maxSlopeDegrees = 50.0f;
    float jumpSpeed = 5.0f;
    float gravityScale = 1.0f;
    CollisionGroup group = CollisionGroup::Player;
    std::uint32_t collidesWith =
        CollisionMask::World | CollisionMask::Player | CollisionMask::Guard;
};

enum class TriggerEventKind : std::uint8_t { Enter, Leave };

/** A body (or a character's capsule) entering or leaving a trigger volume during one sub-step. */
struct TriggerEvent {
    TriggerId trigger{};
    BodyId body{};
    TriggerEventKind kind = TriggerEventKind::Enter;
    int substep = 0; // 0..substeps-1 within the step that reported it
};

/**
 * The simulated world: Bullet's discrete dynamics world (DBVT broadphase, sequential impulse
 * solver) behind Kage types, with trigger volumes and kinematic character controllers of its
 * own. Units are metres, seconds, kilograms and radians; +Y is up; all positions are world
 * space. No Bullet type appears in this header.
 *
 * Order of work in step(dt), repeated `substeps` times with h = dt / substeps:
 * 1. each character (in CharacterId order) takes the velocity and jump set by moveCharacter()
 *    and moves by collide-and-slide convex sweeps against the world as it is at the start of the
 *    sub-step: out of any penetration, up by its step height, along, then down onto the ground
 *    (see CharacterDesc); its capsule is then placed there as a kinematic body;
 * 2. one fixed Bullet step of h: gravity, collision, solver, integration of dynamic bodies
 *    (the moved capsules push dynamic bodies they touch);
 * 3. every trigger tests the candidates the broadphase paired with it in that step (bounds
 *    overlapping; Bullet makes no contacts for them) exactly, GJK on the two shapes where they
 *    stand after the step, and compares the set with the last sub-step's: enter and leave
 *    events are appended, sorted by (trigger id, body id) within the sub-step. A body already
 *    inside when its trigger or the body itself was added enters on the first sub-step; a
 *    removed body leaves on the next one.
 *
 * Determinism: the same sequence of calls gives bit-identical positions, velocities and events.
 * Nothing reads a clock, every container is ordered by id, Bullet runs single-threaded with a
 * fixed step, and there is no interpolation (positions are the simulated ones).
 *
 * \code
 * PhysicsWorld world({.gravity = {0, -9.81f, 0}, .substeps = 2});
 * world.addBody({.shape = BodyShape::Mesh, .mesh = &levelMesh, .mass = 0});  // static level
 * BodyId crate = world.addBody({.shape = BodyShape::Box, .mass = 20, .position = {0, 3, 0}});
 * TriggerId door = world.addTrigger({.extents = {1, 2, 0.5f}, .position = {4, 2, 0}});
 * CharacterId ninja = world.addCharacter({}, {0, 0, 5});
 * world.moveCharacter(ninja, {0, 0, -4}, false);        // run towards -Z
 * world.step(1.0f / 60.0f);
 * for (const TriggerEvent& e : world.triggerEvents())     // door entered/left this step
 *     log(e.trigger, e.body, e.kind);
 * RayHit h = world.raycast(eye, eye + 20.0f * forward,
 *                          {.mask = CollisionMask::World, .ignore = world.characterBody(ninja)});
 * \endcode
 *
 * A PhysicsWorld is not thread-safe: use it, queries included, from one thread at a time (Bullet's
 * broadphase keeps scratch stacks for its ray walks).
 */
class PhysicsWorld {
public:
    explicit PhysicsWorld(const WorldSettings& settings = {});
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld&) = delete;
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;

    const WorldSettings& settings() const;
    void setGravity(const glm::vec3& gravity);

    /** Advances the world by dt seconds in `substeps` fixed sub-steps (see the class comment).
     *  dt <= 0 does nothing. */
    void step(float dt);
    /** Sub-steps run since construction. */
    std::uint64_t substepCount() const;

    // ---- bodies ----
    /** Adds a body; returns 0 when the description cannot make one (no mesh for shape Mesh, an
     *  empty mesh, non-finite numbers), with the reason in lastError(). */
    BodyId addBody(const BodyDesc& desc);
    /** Removes a body (a character's capsule goes with removeCharacter, not here). */
    void removeBody(BodyId body);
    bool contains(BodyId body) const;
    bool isDynamic(BodyId body) const;
    glm::vec3 position(BodyId body) const;
    glm::quat rotation(BodyId body) const;
    glm::vec3 linearVelocity(BodyId body) const;
    glm::vec3 angularVelocity(BodyId body) const;
    /** Teleports a body (velocities kept). A static body may be moved this way too. */
    void setTransform(BodyId body, const glm::vec3& position, const glm::quat& rotation);
    void setLinearVelocity(BodyId body, const glm::vec3& velocity);
    /** An impulse (N·s) at `worldPoint` (the centre of mass by default); wakes the body. */
    void applyImpulse(BodyId body, const glm::vec3& impulse);
    void applyImpulse(BodyId body, const glm::vec3& impulse, const glm::vec3& worldPoint);
    /** Whether the body has been put to sleep (at rest long enough). */
    bool sleeping(BodyId body) const;

    // ---- queries (see QueryFilter: triggers are never hit) ----
    RayHit raycast(const glm::vec3& from, const glm::vec3& to,
                   const QueryFilter& filter = {}) const;
    /** Every body the ray crosses, nearest first (ties by body id). */
    std::vector<RayHit> raycastAll(const glm::vec3& from, const glm::vec3& to,
                                   const QueryFilter& filter = {}) const;
    /** N rays in, N closest hits out (`hits.size()` must be at least `rays.size()`). */
    void raycastBatch(std::span<const Ray> rays, std::span<RayHit> hits) const;
    SweepHit sweepSphere(float radius, const glm::vec3& from, const glm::vec3& to,
                         const QueryFilter& filter = {}) const;
    /** An upright capsule (radius, total height) whose centre moves from `from` to `to`. A
     *  sweep of zero length hits nothing. */
    SweepHit sweepCapsule(float radius, float height, const glm::vec3& from, const glm::vec3& to,
                          const QueryFilter& filter = {}) const;

    // ---- trigger volumes ----
    TriggerId addTrigger(const TriggerDesc& desc);
    void removeTrigger(TriggerId trigger);
    void setTriggerTransform(TriggerId trigger, const glm::vec3& position,
                             const glm::quat& rotation);
    /** The events of the last step() (all its sub-steps, in order). */
    const std::vector<TriggerEvent>& triggerEvents() const;
    /** Who is inside now, by id. */
    std::vector<BodyId> overlaps(TriggerId trigger) const;

    // ---- character controllers ----
    CharacterId addCharacter(const CharacterDesc& desc, const glm::vec3& feet);
    void removeCharacter(CharacterId character);
    /** The horizontal velocity (m/s; y is ignored) the character walks at from the next step on,
     *  until changed, and whether to jump (once, at the first sub-step of the next step it is
     *  grounded in; dropped when it is airborne all that step). */
    void moveCharacter(CharacterId character, const glm::vec3& desiredHorizontalVelocity,
                       bool jump);
    /** Puts the character's feet there (no sweep), its vertical speed to 0. */
    void setCharacterPosition(CharacterId character, const glm::vec3& feet);
    glm::vec3 position(CharacterId character) const; // the feet
    glm::vec3 velocity(CharacterId character) const; // over the last sub-step, m/s
    bool grounded(CharacterId character) const;
    BodyId characterBody(CharacterId character) const;

    /** Why the last add*() returned 0 ("" when it did not). */
    const std::string& lastError() const;

private:
    struct Impl; // internal/WorldImpl.h: the Bullet world and the records behind the ids
    std::unique_ptr<Impl> m_impl;
};

} // namespace kage::physics
