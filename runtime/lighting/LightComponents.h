#pragma once

#include "runtime/core/Property.h"
#include "runtime/geometry/Lighting.h"
#include "runtime/scene/Entity.h"

#include <glm/vec3.hpp>

#include <vector>

namespace kage::scene {
class EntityManager;
}

namespace kage::lighting {

/**
 * The scene's lights as data, below the renderer: the Light and SoundHalo components' classes
 * and the light level at a point. The renderer draws these lights; the HUD's light bar and the
 * guards' perception (issue 17) read lightLevelAt() without linking the renderer, so the number
 * the player sees is the number guards see. The types are registered by the Render module
 * (render/Module.cpp, which binds each property to a member here); this layer only reads them.
 * \code
 * float level = lighting::lightLevelAt(engine.entities(), playerPosition,
 * engine.simulatedSeconds()); \endcode
 */

/** The Light component (point, box or directional): each member is its property of that name. */
class LightComponent : public scene::Component {
public:
    geometry::LightType type =
        geometry::LightType::Point; // values() order: point, box, directional
    core::Colour colour;
    float intensity = 1;
    float range = 10;
    glm::vec3 extents{1, 1, 1};
    glm::vec3 direction{0, -1, 0};
    bool castShadows = false;
};

/** The SoundHalo component: the growing, fading box its entity's Light becomes (thesis 6.3.3.2).
 *  `halo` holds the properties start, end, startExtents, endExtents, startIntensity and
 *  endIntensity. */
class SoundHaloComponent : public scene::Component {
public:
    geometry::SoundHalo halo;
};

/** The ambient term the renderer lights with unless its host sets another (Renderer::setAmbient);
 *  the light level counts it too. */
inline constexpr glm::vec3 kDefaultAmbient{0.04f, 0.045f, 0.06f};

/** The light an entity's Light component gives at `time` at `position` (a SoundHalo on the
 *  same entity grows and fades it); false when the entity has no light or it is off then. */
bool entityLight(const scene::Entity& entity, const glm::vec3& position, double time,
                 geometry::Light& out);

/** Every light of the scene at `time` (entities pending destruction left out), in entity order,
 *  each at its entity's Transform position (the origin without one). */
std::vector<geometry::Light> collectLights(const scene::EntityManager& entities, double time);

/** How lit `point` is at `time`, 0..1: geometry::lightLevelAt over collectLights() and `ambient`.
 *  The one function the HUD and perception read. */
float lightLevelAt(const scene::EntityManager& entities, const glm::vec3& point, double time,
                   glm::vec3 ambient = kDefaultAmbient);

} // namespace kage::lighting
