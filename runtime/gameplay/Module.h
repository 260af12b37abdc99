#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::gameplay {

/**
 * The module "Gameplay": PlayerStart, Health, Pickup and Score (a primary entity), their classes
 * in Components.h. The rules they follow in play (death, pickups, score, the mission's end) are
 * gameplay::RulesSystem's; docs/gameplay.md describes them.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::gameplay
