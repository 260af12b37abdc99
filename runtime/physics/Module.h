#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::physics {

/**
 * The module "Physics": PhysicsWorld (primary entity), RigidBody and TriggerVolume. The Bullet
 * simulation and trigger overlap events arrive with the physics work; the studio edits their
 * data now.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::physics
