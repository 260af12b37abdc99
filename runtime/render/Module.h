#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::render {

/**
 * The module "Render": component types drawn by the renderer (Renderer::submitScene) — Mesh
 * (with LOD levels and switch distances), Light (point, box, directional), Camera, SoundHalo
 * (the box light that grows and fades with a sound), SoundWave (the per-fragment wavefront),
 * Water, Skydome and ParticleSystem (presets; particles outlive their entity).
 */
void registerModule(scene::Registries& registries);

} // namespace kage::render
