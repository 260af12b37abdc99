#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::audio {

/**
 * The module "Audio": SoundSource (a sound in the world, and the noise guards hear) and
 * AmbientMusic (the primary entity that layers the tension music). Playback through OpenAL and
 * the noise events guards perceive arrive with the audio work.
 */
void registerModule(scene::Registries& registries);

} // namespace kage::audio
