#include "runtime/lighting/LightComponents.h"

#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/EntityManager.h"

namespace kage::lighting {

namespace {

/** The entity's Transform position. Transform is the Core module's plain component (no class of
 *  its own yet), so it is still read by name. */
} // namespace

bool entityLight(const scene::Entity& entity, const glm::vec3& position, double time,
                 geometry::Light& out) {
    const auto* component = entity.find<LightComponent>();
    if (!component) return false;
    geometry::Light light;
    light.type = component->type;
    light.colour = {component->colour.r, component->colour.g, component->colour.b};
    light.intensity = component->intensity;
    light.range = component->range;
    light.extents = component->extents;
    light.direction = component->direction;
    light.position = position;
    if (const auto* halo = entity.find<SoundHaloComponent>())
        if (!halo->halo.at(time, light)) return false;
    out = light;
    return true;
}

std::vector<geometry::Light> collectLights(const scene::EntityManager& entities, double time) {
    std::vector<geometry::Light> lights;
    for (const scene::Entity* e : entities.entities()) {
        if (e->isPendingDestroy()) continue;
        if (geometry::Light light; entityLight(*e, scene::positionOf(*e), time, light))
            lights.push_back(light);
    }
    return lights;
}

float lightLevelAt(const scene::EntityManager& entities, const glm::vec3& point, double time,
                   glm::vec3 ambient) {
    return geometry::lightLevelAt(collectLights(entities, time), point, ambient);
}

} // namespace kage::lighting
