#pragma once

#include <glm/vec3.hpp>

namespace kage::scene {
class Entity;
class EntityManager;
} // namespace kage::scene

namespace kage::gameplay {

class PhysicsSystem;

/** Where the follow camera looks from and at, and whether the world pulled it in. */
struct CameraPose {
    glm::vec3 eye{0.0f};
    glm::vec3 target{0.0f};
    bool pulledIn = false; // the static world was between the head and the desired eye
    float distance = 0.0f; // eye to target, metres
};

/**
 * The third-person follow camera (thesis 6.7): behind and above the followed character's head,
 * turned by the look yaw and pitch, pulled in when the world is in the way.
 *
 * Order of work in pose():
 * 1. the target: the subject's head, `headHeight` above its feet (a Character's height minus
 *    `headBelowTop`, else `headHeight`), plus `targetLift`;
 * 2. the look direction from yaw (about +Y; 0 faces −Z, 90 faces +X) and pitch (up positive);
 *    the desired eye is `distance` behind the target along it, `height` higher;
 * 3. a sphere of `radius` is swept from the target to the desired eye against the static world
 *    only (QueryFilter mask World, ignoring the subject's own capsule). Trigger volumes are never
 *    hit by queries (physics::QueryFilter), so a volume cannot pull the camera in — the thesis's
 *    camera bug (6.7.1). On a hit the eye is where the sphere's centre touched, so the near
 *    plane (closer than `radius`) never crosses the wall; it is kept at least `minDistance`
 *    from the target.
 *
 * A pure function of the world's state and its arguments: no clock and no smoothing state, so a
 * replay shows the same frames.
 *
 * \code
 * FollowCamera camera;
 * scene::Entity* subject = FollowCamera::subject(engine.entities(), cameraEntity);
 * CameraPose pose = camera.pose(*engine.physics(), *subject, session.lookYaw, session.lookPitch);
 * view.lookAt(pose.eye, pose.target);
 * \endcode
 */
class FollowCamera {
public:
    float distance = 3.0f;    // metres behind the target
    float height = 0.5f;      // metres above the line behind the target
    float radius = 0.2f;      // the swept sphere: how far the eye keeps from walls
    float minDistance = 0.3f; // never closer to the target than this
    float headHeight = 1.6f;  // above the feet, without a Character
    float headBelowTop = 0.15f;
    float targetLift = 0.0f;

    CameraPose pose(const PhysicsSystem& physics, const scene::Entity& subject, float yawDegrees,
                    float pitchDegrees) const;

    /** Whom a camera follows: the entity its Camera component's `follow` references
     *  (`@Player.Transform` follows Player), else the player (the entity with the
     *  PlayerController); null when there is neither. `camera` may be null. */
    static scene::Entity* subject(const scene::EntityManager& entities,
                                  const scene::Entity* camera);
};

} // namespace kage::gameplay
