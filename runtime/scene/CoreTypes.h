#pragma once

namespace kage::scene {

class Registries;

/** The module "Core": component types every entity may use (Transform, Tags). */
void registerCoreTypes(Registries& registries);

} // namespace kage::scene
