#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::audio {

/**
 * The module "Audio": SoundSource (a sound in the world, and the noise guards hear) and
 * AmbientMusic (the primary entity that layers the tension music). Data only: nothing plays
 * sound and no noise events are sent yet; the studio edits and validates them.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::audio
