#pragma once

#include "runtime/physics/PhysicsWorld.h"
#include "runtime/scene/Entity.h"

#include <glm/vec3.hpp>

#include <string>

namespace kage::physics {

/**
 * The typed side of the Physics module's components: each class holds its properties as members
 * (bound with ComponentTypeBuilder::bind in Module.cpp, so a member always equals its property),
 * which is what gameplay::PhysicsSystem reads each step instead of looking properties up by name.
 *
 * A component that changes what its body is made of (shape, size, mass, group) marks itself
 * `rebuild`; the physics system makes the body again at its next step and clears the mark.
 */
class PhysicsComponent : public scene::Component {
public:
    /** Set on every edit after creation; the physics system clears it when it remade the body. */
    bool rebuild = false;
    void onPropertyChanged(int /*index*/) override { rebuild = true; }
};

/** PhysicsWorld (primary entity): gravity and sub-steps of the simulated world. */
class PhysicsWorldComponent : public scene::Component {
public:
    WorldSettings settings;
};

/** RigidBody: the body of an entity, in the Transform's place and scale. The shape enum is in the
 *  order of BodyShape, the group in the order of CollisionGroup. */
class RigidBody : public PhysicsComponent {
public:
    BodyShape shape = BodyShape::Box;
    glm::vec3 extents{0.5f};
    float mass = 1.0f;
    float friction = 0.5f;
    float restitution = 0.0f;
    CollisionGroup group = CollisionGroup::World;
};

/** Character: the kinematic capsule of the player or a guard, its feet at the Transform. The
 *  group (Player or Guard) is not a property: the entity with the PlayerController is the player,
 *  every other character a guard. */
class Character : public PhysicsComponent {
public:
    CharacterDesc desc;
};

/** Who sets a trigger volume off (TriggerVolume.filter, in the order of its values). */
enum class TriggerFilter : std::uint8_t { Player, Guards, Any, Tag };

/** TriggerVolume: a box that notices who enters and leaves it; the trigger system runs its
 *  commands. */
class TriggerVolume : public PhysicsComponent {
public:
    glm::vec3 extents{1.0f};
    TriggerFilter filter = TriggerFilter::Player;
    std::string tag;
    std::string onEnter;
    std::string onLeave;
    std::string footstepSurface = "none";
    bool once = false;

    /** Only the volume's size and filter remake it (a remade volume sees everyone inside enter
     *  again); its commands and surface are read when they are needed. */
    void onPropertyChanged(int index) override {
        const std::string& property = type().properties.at(std::size_t(index)).name;
        if (property == "extents" || property == "filter") rebuild = true;
    }

    /** The collision groups the volume must detect for its filter (the trigger system checks
     *  tags): player → Player, guards → Guard, any and tag → every solid group. */
    std::uint32_t detects() const {
        switch (filter) {
        case TriggerFilter::Player:
            return CollisionMask::Player;
        case TriggerFilter::Guards:
            return CollisionMask::Guard;
        default:
            return CollisionMask::Solid;
        }
    }
};

} // namespace kage::physics
