#pragma once

#include <glm/vec3.hpp>

#include <vector>

namespace kage::geometry {

enum class LightType { Point, Box, Directional };

/**
 * A light as plain data in world space: what the renderer draws and what the light level at a
 * point is summed from. Made from the scene's Light components by lighting::collectLights (or by
 * hand: the renderer's tests, the play view's default moon). No scene, no GL: perception (issue
 * 17) and the HUD read the same records the renderer draws.
 */
struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0, 0, 0};
    glm::vec3 colour{1, 1, 1};
    float intensity = 1;
    float range = 10;              // point: distance at which it fades to zero
    glm::vec3 extents{1, 1, 1};    // box: half size
    glm::vec3 direction{0, -1, 0}; // directional: the way the light travels
    bool halo = false;             // box: a sound halo (drawn with its own texture; not light)
};

/**
 * The sound halo light (the thesis's chosen approach, 6.3.3.2): a box light whose half
 * extents and intensity are interpolated linearly between `start` and `end` seconds; outside
 * that interval it is off.
 */
struct SoundHalo {
    double start = 0, end = 1;
    glm::vec3 startExtents{0.5f, 1, 0.5f}, endExtents{6, 2, 6};
    float startIntensity = 2, endIntensity = 0;

    /** Makes `light` the halo's box at `time` (marked Light::halo), or false when the halo is not
     *  alive then (`light` untouched). */
    bool at(double time, Light& light) const;
};

/**
 * How lit a point is, 0..1 (the HUD's light bar, what guards see): the luminance (Rec. 709
 * weights) of the ambient term plus every light's colour x intensity x attenuation at the point,
 * clamped. Attenuation follows the lit shader without the surface: point (1 - d / range)^2 as in
 * lighting.glsl; box inside the box only, the shader's attenuation and falloff textures
 * approximated by linear ramps to the box's edges; directional 1. Sound halos (Light::halo) do
 * not count. Nothing is occluded here: walls between a light and the point are perception's.
 * \code
 * std::vector<geometry::Light> lights{{.position = {0, 3, 0}, .range = 10}};
 * float level = geometry::lightLevelAt(lights, {0, 0, 0}); // (1 - 3/10)^2 = 0.49
 * \endcode
 */
float lightLevelAt(const std::vector<Light>& lights, const glm::vec3& point,
                   glm::vec3 ambient = glm::vec3(0));

} // namespace kage::geometry
