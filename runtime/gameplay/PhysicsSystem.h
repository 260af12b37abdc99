#pragma once

#include "runtime/physics/PhysicsWorld.h"
#include "runtime/scene/System.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace kage::scene {
class Entity;
}

namespace kage::gameplay {

/**
 * The physics stage of the engine's step: keeps a physics::PhysicsWorld equal to the scene's
 * physics components and steps it.
 *
 * * World settings: the PhysicsWorld component of the scene's primary entity (gravity,
 *   substeps); the project's `<setting name="gravity">` is the default when the scene has none.
 * * Every entity with a RigidBody and a Transform gets a body: mass 0 is static (shape `mesh`
 *   makes a triangle mesh of the entity's Mesh component's `mesh`, in the entity's scale), mass
 *   > 0 dynamic (box / sphere / capsule primitives, or the convex hull of the mesh), with the
 *   component's friction, restitution and collision group.
 * * Every entity with a Character component and a Transform gets a character controller: the
 *   Transform's position is its feet; the entity with the PlayerController is in the Player
 *   group, every other character in Guard. (A Character takes the place of a RigidBody on the
 *   same entity.)
 * * Every entity with a TriggerVolume and a Transform gets a trigger volume of its extents,
 *   detecting the groups its `filter` names (player: Player; guards: Guard; any and tag: every
 *   solid group — the trigger system checks tags). The trigger system reads
 *   PhysicsWorld::triggerEvents() after the step and maps ids back with entityOfTrigger().
 * * Each step: physics::PhysicsWorld::step(fixedStep); dynamic bodies' and characters' new
 *   positions (and bodies' rotations) are written back to their Transforms — only awake bodies,
 *   only values that changed. A Transform edited by someone else (the console, a command)
 *   teleports the body at the next step; a changed scale, or an edit of a RigidBody's or
 *   Character's properties (a TriggerVolume's extents or filter), remakes it.
 * * Entities that come or go (EntityManager::generation) get or lose their bodies at the next
 *   step; bodies are keyed by Entity::serial().
 *
 * The other gameplay systems use it for what the world knows: which body is whose, the
 * character of an entity, the raw world for queries and trigger volumes. A static mesh body
 * whose mesh is missing or does not import refuses the load at the entity's file:line:col; the
 * same in an entity made while playing is logged. docs/physics.md has the whole picture.
 *
 * \code
 * gameplay::PhysicsSystem& physics = *engine.physics();
 * physics::RayHit h = physics.world().raycast(eye, eye + 20.0f * forward,
 *                                             {.mask = physics::CollisionMask::World});
 * if (h.hit) seen = physics.entityOf(h.body); // null for a body nobody owns
 * \endcode
 */
class PhysicsSystem : public scene::System {
public:
    PhysicsSystem();
    ~PhysicsSystem() override;

    std::string_view name() const override { return "physics"; }
    void load(scene::WorldContext& world, core::Diagnostics& diagnostics) override;
    void step(scene::WorldContext& world) override;
    void clear() override;

    physics::PhysicsWorld& world() { return *m_world; }
    const physics::PhysicsWorld& world() const { return *m_world; }

    /** The body of an entity's RigidBody, or of its character's capsule; 0 when none. */
    physics::BodyId bodyOf(const scene::Entity& entity) const;
    /** The character controller of an entity with a Character component; 0 when none. */
    physics::CharacterId characterOf(const scene::Entity& entity) const;
    /** Whose body (a RigidBody's, or a character's capsule) this is; null when nobody's. */
    scene::Entity* entityOf(physics::BodyId body) const;
    /** The trigger volume of an entity's TriggerVolume; 0 when none. */
    physics::TriggerId triggerOf(const scene::Entity& entity) const;
    /** Whose TriggerVolume this is; null when nobody's. */
    scene::Entity* entityOfTrigger(physics::TriggerId trigger) const;

private:
    struct Impl;
    std::unique_ptr<physics::PhysicsWorld> m_world;
    std::unique_ptr<Impl> m_impl;
};

} // namespace kage::gameplay
