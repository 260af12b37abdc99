#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::ai {

/**
 * Registers the AI module: the Agent, AIManager and PatrolRoute component types, and the
 * built-in senses and states in `registries.extension<ai::Library>()` (where other modules
 * add theirs). The engine calls it from its module list.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::ai
