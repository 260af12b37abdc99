#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::physics {

/**
 * The module "Physics": PhysicsWorld (primary entity), RigidBody, TriggerVolume and Character,
 * each a typed component (Components.h). gameplay::PhysicsSystem makes bodies, volumes and
 * character controllers of them and steps the world; the studio edits them.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::physics
