#include "runtime/audio/Module.h"

#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

namespace kage::audio {

void registerModule(scene::Registries& registries) {
    scene::registerModule(registries, "Audio", [](scene::Registries& r) {
        r.component("SoundSource",
                    "A sound placed in the world, and its noise level for guards' hearing. Drawn "
                    "as a sound wavefront in the game; not played aloud yet.")
            .property("sound", "asset", "", "Sound file (WAV or OGG).")
            .property("volume", "float", "1", "Playback gain.")
            .range(0, 10)
            .property("radius", "float", "10", "Distance in metres at which the sound fades out.")
            .range(0, 10000)
            .property("loop", "bool", "false", "Whether the sound repeats.")
            .property("autoplay", "bool", "false", "Whether the sound starts with the level.")
            .property("noise", "float", "0",
                      "How loud the sound is to guards (0 silent, 1 a footstep on wood).")
            .range(0, 100)
            .done();
        r.component("AmbientMusic",
                    "Primary entity: the music of the level, a calm and a tension layer with their "
                    "cross-fade time. Data only: no music plays yet.")
            .property("calm", "asset", "", "Music played while no guard is alerted.")
            .property("tension", "asset", "", "Layer brought in while a guard is alerted.")
            .property("fadeSeconds", "float", "2", "Cross-fade time in seconds.")
            .range(0, 60)
            .done();
    });
}

} // namespace kage::audio
