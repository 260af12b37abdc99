#include "runtime/physics/Module.h"

#include "runtime/physics/Components.h"
#include "runtime/scene/Module.h"
#include "runtime/scene/Registry.h"

namespace kage::physics {

namespace {

void registerCharacter(scene::Registries& r) {
    r.component("Character",
                "The kinematic capsule of the player or a guard (the physics system's character "
                "controller): its feet are the Transform's position. The entity with the "
                "PlayerController is in the player's collision group, every other character in "
                "the guards'. Defaults fit a 1.8 m human.")
        .instances<Character>()
        .property("radius", "float", "0.3", "Capsule radius in metres.")
        .range(0.05, 10)
        .bind(&Character::desc, &CharacterDesc::radius)
        .property("height", "float", "1.8",
                  "Total height, feet to the top of the head, metres (at least 2 × radius).")
        .range(0.1, 20)
        .bind(&Character::desc, &CharacterDesc::height)
        .property("stepHeight", "float", "0.35",
                  "Ledges up to this high are climbed while walking (stairs), metres.")
        .range(0, 5)
        .bind(&Character::desc, &CharacterDesc::stepHeight)
        .property("maxSlope", "float", "50",
                  "Steepest walkable ground in degrees; steeper ground is a wall.")
        .range(0, 89)
        .bind(&Character::desc, &CharacterDesc::maxSlopeDegrees)
        .property("jumpSpeed", "float", "5",
                  "Upward speed a jump starts with, m/s (5 m/s: about 1.3 m high).")
        .range(0, 100)
        .bind(&Character::desc, &CharacterDesc::jumpSpeed)
        .done();
}

void registerTriggerVolume(scene::Registries& r) {
    r.component("TriggerVolume",
                "A box that reacts when chosen entities enter or leave it: it runs commands "
                "in the command language and may set the footstep surface. The physics system "
                "makes it a ghost volume that reports who enters and leaves it.")
        .instances<TriggerVolume>()
        .property("extents", "vec3", "1 1 1",
                  "Half-size of the box in metres (rotated by the Transform).")
        .range(0, 10000)
        .bind(&TriggerVolume::extents)
        .property("filter", "enum", "player",
                  "Who sets it off: the player, guards, anyone, or entities with a tag.")
        .values({"player", "guards", "any", "tag"})
        .bind(&TriggerVolume::filter)
        .property("tag", "string", "",
                  "With filter=tag: the tag an entity must carry (Tags component).")
        .bind(&TriggerVolume::tag)
        .property("onEnter", "string", "",
                  "Commands run when a matching entity enters (one per line).")
        .holdsCommands()
        .bind(&TriggerVolume::onEnter)
        .property("onLeave", "string", "", "Commands run when a matching entity leaves.")
        .holdsCommands()
        .bind(&TriggerVolume::onLeave)
        .property("footstepSurface", "enum", "none",
                  "Surface under the feet inside the volume; sets footstep sounds and their noise.")
        .values({"none", "stone", "wood", "floorboard", "grass", "gravel", "water", "tatami"})
        .bind(&TriggerVolume::footstepSurface)
        .property("once", "bool", "false", "Whether the volume fires only the first time.")
        .bind(&TriggerVolume::once)
        .done();
}

} // namespace

void registerModule(scene::Registries& registries) {
    scene::registerModule(registries, "Physics", [](scene::Registries& r) {
        r.component("PhysicsWorld",
                    "Primary entity (the thesis's priPhysics): the simulated world (Bullet), "
                    "stepped by the physics system. Without one, the project's `gravity` setting "
                    "applies.")
            .instances<PhysicsWorldComponent>()
            .property("gravity", "vec3", "0 -9.81 0", "Gravity in m/s².")
            .bind(&PhysicsWorldComponent::settings, &WorldSettings::gravity)
            .property("substeps", "int", "1", "Physics steps per engine step.")
            .range(1, 16)
            .bind(&PhysicsWorldComponent::settings, &WorldSettings::substeps)
            .done();
        r.component(
             "RigidBody",
             "A body for the physics simulation, placed and scaled by the Transform: mass 0 is "
             "static (shape mesh: a triangle mesh of the entity's Mesh), mass > 0 dynamic (a "
             "primitive, or the convex hull of the Mesh), moved by the physics system.")
            .instances<RigidBody>()
            .property("shape", "enum", "box", "Collision shape: box, sphere, capsule or mesh.")
            .values({"box", "sphere", "capsule", "mesh"})
            .bind(&RigidBody::shape)
            .property("extents", "vec3", "0.5 0.5 0.5",
                      "Half-size of a box, or radius (x) and half-height (y).")
            .range(0, 10000)
            .bind(&RigidBody::extents)
            .property("mass", "float", "1", "Mass in kg; 0 makes the body static.")
            .range(0, 100000)
            .bind(&RigidBody::mass)
            .property("friction", "float", "0.5", "Surface friction.")
            .range(0, 10)
            .bind(&RigidBody::friction)
            .property("restitution", "float", "0",
                      "Bounciness: 0 stops dead, 1 bounces back as high (combined by product).")
            .range(0, 1)
            .bind(&RigidBody::restitution)
            .property("collisionGroup", "enum", "world", "What the body is, for collision masks.")
            .values({"world", "player", "guard", "debris", "pickup"})
            .bind(&RigidBody::group)
            .done();
        registerTriggerVolume(r);
        registerCharacter(r);
    });
}

} // namespace kage::physics
