#include "runtime/gameplay/FollowCamera.h"

#include "runtime/gameplay/PhysicsSystem.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/physics/Components.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/EntityManager.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>

namespace kage::gameplay {

namespace {

glm::vec3 feetOf(const PhysicsSystem& physics, const scene::Entity& subject) {
    if (physics::CharacterId c = physics.characterOf(subject)) return physics.world().position(c);
    return scene::positionOf(subject);
}

} // namespace

CameraPose FollowCamera::pose(const PhysicsSystem& physics, const scene::Entity& subject,
                              float yawDegrees, float pitchDegrees) const {
    const auto* character = subject.find<physics::Character>();
    const float head =
        character ? std::max(character->desc.height - headBelowTop, 0.0f) : headHeight;
    CameraPose pose;
    pose.target = feetOf(physics, subject) + glm::vec3(0.0f, head + targetLift, 0.0f);

    const float yaw = glm::radians(yawDegrees);
    const float pitch = glm::radians(std::clamp(pitchDegrees, -89.0f, 89.0f));
    const glm::vec3 look{std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                         -std::cos(yaw) * std::cos(pitch)};
    const glm::vec3 desired = pose.target - distance * look + glm::vec3(0.0f, height, 0.0f);
    pose.eye = desired;

    const physics::QueryFilter staticWorld{.mask = physics::CollisionMask::World,
                                           .ignore = physics.bodyOf(subject)};
    const physics::SweepHit hit =
        physics.world().sweepSphere(radius, pose.target, desired, staticWorld);
    if (hit.hit) {
        pose.pulledIn = true;
        const glm::vec3 toEye = desired - pose.target;
        const float full = glm::length(toEye);
        const float kept = std::min(std::max(hit.fraction * full, minDistance), full);
        pose.eye = full > 0.0f ? pose.target + toEye * (kept / full) : desired;
    }
    pose.distance = glm::length(pose.eye - pose.target);
    return pose;
}

scene::Entity* FollowCamera::subject(const scene::EntityManager& entities,
                                     const scene::Entity* camera) {
    if (const scene::Component* c = camera ? camera->componentOfType("Camera") : nullptr) {
        const int index = c->type().propertyIndex("follow");
        const auto* ref = index < 0 ? nullptr : std::get_if<core::ComponentRef>(&c->get(index));
        if (ref && !ref->entity.empty()) {
            if (ref->isSelf()) return entities.find(camera->name());
            if (scene::Entity* followed = entities.find(ref->entity)) return followed;
        }
    }
    return findPlayer(entities);
}

} // namespace kage::gameplay
