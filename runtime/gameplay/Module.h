#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::gameplay {

/**
 * The module "Gameplay": PlayerStart, Health, Pickup and Score (a primary entity). Character
 * control, pickups and scoring arrive with the gameplay work.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::gameplay
