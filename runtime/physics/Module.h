#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::physics {

/**
 * The module "Physics": PhysicsWorld (primary entity), RigidBody and TriggerVolume. Data only:
 * nothing simulates bodies or fires triggers yet; the studio edits them and validation checks
 * them.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::physics
