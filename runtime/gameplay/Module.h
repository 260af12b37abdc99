#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::gameplay {

/**
 * The module "Gameplay": PlayerStart, Health, Pickup and Score (a primary entity). Health's
 * commands work; nothing controls a character, collects pickups or keeps score yet.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::gameplay
