#include "runtime/render/Module.h"

#include "runtime/render/Components.h"
#include "runtime/render/Particles.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

namespace kage::render {

void registerModule(scene::Registries& registries) {
    scene::registerModule(registries, "Render", [](scene::Registries& r) {
        auto mesh = r.component(
            "Mesh", "A visible mesh with up to three lower levels of detail switched by camera "
                    "distance. Drawn by the renderer; LOD levels are generated in the studio by "
                    "runtime/geometry's decimation.");
        mesh.instances<MeshComponent>()
            .property("mesh", "asset", "", "The full-detail mesh (OBJ, PLY, OFF, glTF).")
            .bind(&MeshComponent::mesh)
            .property("material", "asset", "",
                      "Material file; empty uses the mesh's own materials.")
            .bind(&MeshComponent::material)
            .property("castShadows", "bool", "true",
                      "Whether the mesh casts shadows (the renderer draws no shadows yet).")
            .bind(&MeshComponent::castShadows)
            .property("visible", "bool", "true", "Whether the mesh is drawn.")
            .bind(&MeshComponent::visible);
        for (int level = 1; level <= MeshComponent::kLodLevels; ++level) {
            std::string n = std::to_string(level);
            const auto slot = std::size_t(level - 1);
            mesh.property("lod" + n + "Mesh", "asset", "",
                          "Mesh used for LOD level " + n + "; empty: no such level.")
                .bind(&MeshComponent::lods, slot, &LodLevel::mesh)
                .property("lod" + n + "Distance", "float", std::to_string(20 * level),
                          "Camera distance in metres from which LOD level " + n + " is drawn.")
                .range(0, 100000)
                .bind(&MeshComponent::lods, slot, &LodLevel::distance);
        }
        mesh.property("lodHysteresis", "float", "0.1",
                      "Fraction of a switch distance the camera must move back before the finer "
                      "level returns.")
            .range(0, 1)
            .bind(&MeshComponent::lodHysteresis)
            .done();
        r.component(
             "Light",
             "A light source: lights the scene in the game window and the play view (point, box, "
             "directional); the sound-visualisation halo light uses the box type.")
            .instances<LightComponent>()
            .property("type", "enum", "point",
                      "point, box (an axis-aligned volume) or directional (moonlight).")
            .values({"point", "box", "directional"}) // geometry::LightType's order
            .bind(&LightComponent::type)
            .property("colour", "colour", "1 1 1 1", "Light colour.")
            .bind(&LightComponent::colour)
            .property("intensity", "float", "1", "Brightness multiplier.")
            .range(0, 1000)
            .bind(&LightComponent::intensity)
            .property("range", "float", "10",
                      "Point light: distance at which the light fades to zero.")
            .range(0, 10000)
            .bind(&LightComponent::range)
            .property("extents", "vec3", "1 1 1", "Box light: half-size of the lit box in metres.")
            .range(0, 10000)
            .bind(&LightComponent::extents)
            .property("direction", "vec3", "0 -1 0",
                      "Directional light: direction the light travels.")
            .bind(&LightComponent::direction)
            .property("castShadows", "bool", "false",
                      "Whether the light casts shadows (the renderer draws no shadows yet).")
            .bind(&LightComponent::castShadows)
            .done();
        r.component("Camera", "A viewpoint: the game window starts at the scene's camera.")
            .instances<CameraComponent>()
            .property("fieldOfView", "float", "60", "Vertical field of view in degrees.")
            .range(1, 179)
            .bind(&CameraComponent::fieldOfView)
            .property("near", "float", "0.1", "Near clip distance in metres.")
            .range(0.001, 1000)
            .bind(&CameraComponent::nearPlane)
            .property("far", "float", "1000", "Far clip distance in metres.")
            .range(0.01, 100000)
            .bind(&CameraComponent::farPlane)
            .property("active", "bool", "false", "Whether this camera is the one rendering.")
            .bind(&CameraComponent::active)
            .property("follow", "reference", "",
                      "The component the camera follows, e.g. @Player.Transform; empty: fixed.")
            .bind(&CameraComponent::follow)
            .done();
        r.component(
             "SoundHalo",
             "The sound made visible as a halo (thesis 6.3.3.2): drives the entity's box Light, "
             "interpolating its extents and intensity between start and end; off outside them.")
            .instances<SoundHaloComponent>()
            .property("start", "float", "0", "Seconds (game clock) when the sound starts.")
            .range(0, 1e9)
            .bind(&SoundHaloComponent::halo, &geometry::SoundHalo::start)
            .property("end", "float", "1", "Seconds (game clock) when the sound has faded.")
            .range(0, 1e9)
            .bind(&SoundHaloComponent::halo, &geometry::SoundHalo::end)
            .property("startExtents", "vec3", "0.5 1 0.5",
                      "Half size of the lit box at the start, in metres.")
            .bind(&SoundHaloComponent::halo, &geometry::SoundHalo::startExtents)
            .property("endExtents", "vec3", "6 2 6",
                      "Half size of the lit box at the end, in metres.")
            .bind(&SoundHaloComponent::halo, &geometry::SoundHalo::endExtents)
            .property("startIntensity", "float", "2", "Brightness at the start.")
            .range(0, 1000)
            .bind(&SoundHaloComponent::halo, &geometry::SoundHalo::startIntensity)
            .property("endIntensity", "float", "0", "Brightness at the end.")
            .range(0, 1000)
            .bind(&SoundHaloComponent::halo, &geometry::SoundHalo::endIntensity)
            .done();
        r.component(
             "SoundWave",
             "The sound made visible as a travelling wavefront (thesis 6.3.3.1): surfaces at "
             "distance d light up with the waveform f(t - d/speed), summed over every sound.")
            .instances<SoundWaveComponent>()
            .property("startTime", "float", "0", "Seconds (game clock) when the sound starts.")
            .range(0, 1e9)
            .bind(&SoundWaveComponent::startTime)
            .property("speed", "float", "8", "Metres per second the wave travels.")
            .range(0.01, 1000)
            .bind(&SoundWaveComponent::speed)
            .property("duration", "float", "0.25",
                      "Seconds the waveform lasts (the ring is speed x duration wide).")
            .range(0.001, 60)
            .bind(&SoundWaveComponent::duration)
            .property("range", "float", "10", "Metres at which the sound has faded to nothing.")
            .range(0, 1000)
            .bind(&SoundWaveComponent::range)
            .property("intensity", "float", "1", "Brightness multiplier.")
            .range(0, 1000)
            .bind(&SoundWaveComponent::intensity)
            .property("waveform", "asset", "",
                      "Image whose first row is this sound's waveform f over its duration; empty: "
                      "Base/textures/waveform.png.")
            .bind(&SoundWaveComponent::waveform)
            .done();
        r.component(
             "Water",
             "A lake or river surface at the entity's position: reflects the sky, shows its bed.")
            .instances<WaterComponent>()
            .property("size", "vec2", "10 10", "Width (x) and depth (z) of the surface in metres.")
            .bind(&WaterComponent::size)
            .property("material", "asset", "",
                      "Water material; empty: Base/materials/Water.kmaterial.")
            .bind(&WaterComponent::material)
            .done();
        r.component("Skydome", "The sky drawn behind the level from a cube map (one per scene).")
            .instances<SkydomeComponent>()
            .property("material", "asset", "", "Sky material; empty: Base/materials/Sky.kmaterial.")
            .bind(&SkydomeComponent::material)
            .done();
        r.component("ParticleSystem",
                    "A particle effect at the entity: waterfall, mist, clouds, torch, blood, "
                    "wood chips. Its particles outlive the entity.")
            .instances<ParticleSystemComponent>()
            .property("preset", "enum", "torch", "Which effect.")
            .values(particlePresetNames())
            .bind(&ParticleSystemComponent::preset)
            .property("rate", "float", "-1",
                      "Particles per second; negative: the preset's (one-shot presets such as "
                      "blood burst once). A rate of its own keeps the emitter running.")
            .range(-1, 100000)
            .bind(&ParticleSystemComponent::rate)
            .done();
    });
}

} // namespace kage::render
