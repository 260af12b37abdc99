#include "runtime/scene/CoreTypes.h"

#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

namespace kage::scene {

void registerCoreTypes(Registries& registries) {
    registerModule(registries, "Core", [](Registries& r) {
        r.component("Transform",
                    "Where an entity is: position, rotation and scale in world space (the thesis's "
                    "WorldPosition). Read by every system that places things.")
            .instances<Transform>()
            .property("position", "vec3", "0 0 0", "Position in metres.")
            .bind(&Transform::position)
            .property("rotation", "quat", "1 0 0 0",
                      "Orientation (w x y z); the studio shows Euler angles.")
            .bind(&Transform::rotation)
            .property("scale", "vec3", "1 1 1", "Scale along each local axis.")
            .range(0.0001, 10000)
            .bind(&Transform::scale)
            .done();
        r.component(
             "Tags",
             "Free-form labels (space separated) that trigger filters and scripts match against.")
            .property("tags", "string", "", "Labels, separated by spaces.")
            .done();
    });
}

} // namespace kage::scene
