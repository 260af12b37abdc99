#pragma once

namespace kage::scene {
class Registries;
}

namespace kage::render {

/**
 * The module "Render": component types drawn by the renderer — Mesh (with LOD levels and switch
 * distances), Light (point, box, directional) and Camera. Their data is edited in the studio
 * today; drawing them arrives with the renderer work (issue "Runtime renderer and game window").
 */
void registerModule(scene::Registries& registries);

} // namespace kage::render
