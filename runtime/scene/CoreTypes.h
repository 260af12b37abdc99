#pragma once

#include "runtime/scene/Entity.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace kage::scene {

class Registries;

/** The module "Core": component types every entity may use (Transform, Tags). */
void registerCoreTypes(Registries& registries);

/** The Transform component: where an entity is in world space, read by every system that places
 *  things (its properties `position`, `rotation`, `scale` are bound to these members). */
class Transform : public Component {
public:
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

/** An entity's position: its Transform's, or the origin when it has none. */
inline glm::vec3 positionOf(const Entity& entity) {
    const Transform* t = entity.find<Transform>();
    return t ? t->position : glm::vec3(0.0f);
}

} // namespace kage::scene
