#include "runtime/physics/Module.h"

#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

namespace kage::physics {

void registerModule(scene::Registries& registries) {
    scene::registerModule(registries, "Physics", [](scene::Registries& r) {
        r.component("PhysicsWorld",
                    "Primary entity (the thesis's priPhysics): the simulated world. Stepped by the "
                    "physics work (Bullet).")
            .property("gravity", "vec3", "0 -9.81 0", "Gravity in m/s².")
            .property("substeps", "int", "1", "Physics steps per engine step.")
            .range(1, 16)
            .done();
        r.component("RigidBody",
                    "A body for the physics simulation: shape, mass, friction and collision group. "
                    "Data only: nothing simulates it yet.")
            .property("shape", "enum", "box", "Collision shape: box, sphere, capsule or mesh.")
            .values({"box", "sphere", "capsule", "mesh"})
            .property("extents", "vec3", "0.5 0.5 0.5",
                      "Half-size of a box, or radius (x) and half-height (y).")
            .range(0, 10000)
            .property("mass", "float", "1", "Mass in kg; 0 makes the body static.")
            .range(0, 100000)
            .property("friction", "float", "0.5", "Surface friction.")
            .range(0, 10)
            .property("collisionGroup", "enum", "world", "What the body is, for collision masks.")
            .values({"world", "player", "guard", "debris", "pickup"})
            .done();
        r.component("TriggerVolume",
                    "A box that reacts when chosen entities enter or leave it: it runs commands "
                    "in the command language and may set the footstep surface. Placed and edited "
                    "in the studio; nothing fires it in play yet.")
            .property("extents", "vec3", "1 1 1",
                      "Half-size of the box in metres (rotated by the Transform).")
            .range(0, 10000)
            .property("filter", "enum", "player",
                      "Who sets it off: the player, guards, anyone, or entities with a tag.")
            .values({"player", "guards", "any", "tag"})
            .property("tag", "string", "",
                      "With filter=tag: the tag an entity must carry (Tags component).")
            .property("onEnter", "string", "",
                      "Commands run when a matching entity enters (one per line).")
            .holdsCommands()
            .property("onLeave", "string", "", "Commands run when a matching entity leaves.")
            .holdsCommands()
            .property(
                "footstepSurface", "enum", "none",
                "Surface under the feet inside the volume; sets footstep sounds and their noise.")
            .values({"none", "stone", "wood", "floorboard", "grass", "gravel", "water", "tatami"})
            .property("once", "bool", "false", "Whether the volume fires only the first time.")
            .done();
    });
}

} // namespace kage::physics
