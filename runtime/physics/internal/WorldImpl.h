#pragma once

// The Bullet side of PhysicsWorld: included only by runtime/physics/*.cpp.

#include "runtime/physics/PhysicsWorld.h"

#include <BulletCollision/CollisionDispatch/btGhostObject.h>
#include <btBulletDynamicsCommon.h>

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace kage::physics {

/** What a btCollisionObject is, kept in its user index 2 (its id is in user index 1). */
enum class ObjectKind : int { Static = 0, Dynamic = 1, Character = 2, Trigger = 3 };

inline btVector3 toBt(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
inline glm::vec3 toGlm(const btVector3& v) {
    return {v.x(), v.y(), v.z()};
}
inline btQuaternion toBt(const glm::quat& q) {
    return {q.x, q.y, q.z, q.w};
}
inline glm::quat toGlm(const btQuaternion& q) {
    return {q.w(), q.x(), q.y(), q.z()};
}

inline ObjectKind kindOf(const btCollisionObject* object) {
    return static_cast<ObjectKind>(object->getUserIndex2());
}
inline std::uint32_t idOf(const btCollisionObject* object) {
    return static_cast<std::uint32_t>(object->getUserIndex());
}

/** Pairs that need narrow-phase work: the groups and masks agree both ways, and one side moves
 *  under the simulation (dynamic), or one side is a trigger and the other a character. Static
 *  against static, character against static, trigger against static never pair: characters meet
 *  the world through their own sweeps, so those pairs would be contact work nobody reads. */
struct OverlapFilter final : btOverlapFilterCallback {
    bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
        if ((a->m_collisionFilterGroup & b->m_collisionFilterMask) == 0 ||
            (b->m_collisionFilterGroup & a->m_collisionFilterMask) == 0)
            return false;
        const ObjectKind ka = kindOf(static_cast<const btCollisionObject*>(a->m_clientObject));
        const ObjectKind kb = kindOf(static_cast<const btCollisionObject*>(b->m_clientObject));
        if (ka == ObjectKind::Dynamic || kb == ObjectKind::Dynamic)
            return ka != ObjectKind::Trigger || kb != ObjectKind::Trigger;
        return (ka == ObjectKind::Trigger && kb == ObjectKind::Character) ||
               (ka == ObjectKind::Character && kb == ObjectKind::Trigger);
    }
};

struct BodyRecord {
    ObjectKind kind = ObjectKind::Static;
    // A triangle mesh keeps its (scaled) copy of the arrays Bullet reads in place.
    std::vector<btScalar> vertices;
    std::vector<int> indices;
    std::unique_ptr<btTriangleIndexVertexArray> meshArrays;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btRigidBody> body;
};

struct TriggerRecord {
    std::unique_ptr<btBoxShape> shape;
    std::unique_ptr<btPairCachingGhostObject> ghost;
    std::vector<BodyId> inside; // sorted by id
    std::vector<BodyId> scratch;
};

struct CharacterRecord {
    CharacterDesc desc;
    BodyId body{};
    glm::vec3 feet{0.0f};
    glm::vec3 wish{0.0f}; // desired horizontal velocity, y = 0
    bool jump = false;
    bool grounded = false;
    float verticalSpeed = 0.0f;
    glm::vec3 velocity{0.0f};
    float cosMaxSlope = 0.64f;
    std::unique_ptr<btCapsuleShape> shape;
};

struct PhysicsWorld::Impl {
    explicit Impl(const WorldSettings& s);
    ~Impl();

    WorldSettings settings;
    std::string lastError;
    std::uint64_t substeps = 0;

    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{&configuration};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    OverlapFilter filter;
    btGhostPairCallback ghostPairs;
    std::unique_ptr<btDiscreteDynamicsWorld> world;

    std::vector<std::unique_ptr<BodyRecord>> bodies;          // [id - 1], null once removed
    std::vector<std::unique_ptr<TriggerRecord>> triggers;     // [id - 1]
    std::vector<std::unique_ptr<CharacterRecord>> characters; // [id - 1]
    std::vector<TriggerEvent> events;

    BodyRecord* body(BodyId id) const;
    btRigidBody* rigid(BodyId id) const;
    TriggerRecord* trigger(TriggerId id) const;
    CharacterRecord* character(CharacterId id) const;

    BodyId insertBody(std::unique_ptr<BodyRecord> record, CollisionGroup group, std::uint32_t mask);
    void eraseBody(BodyId id);

    void moveCharacters(float h);
    void moveCharacter(CharacterRecord& c, float h);
    void updateTriggers(int substep);
};

/** The dispatcher's near callback: the default one, except for pairs with a trigger, which get no
 *  contact work (updateTriggers tests them itself). */
void skipTriggerPairs(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                      const btDispatcherInfo& info);

/** A query callback's filter: groups in the mask, never a trigger, never the ignored body. */
inline bool queryAccepts(const btBroadphaseProxy* proxy, std::uint32_t mask, BodyId ignore) {
    if ((static_cast<std::uint32_t>(proxy->m_collisionFilterGroup) & mask) == 0) return false;
    const auto* object = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    if (kindOf(object) == ObjectKind::Trigger) return false;
    return idOf(object) != ignore.value;
}

/** Closest convex sweep hit, filtered like a query (see queryAccepts). */
struct ClosestSweep final : btCollisionWorld::ClosestConvexResultCallback {
    ClosestSweep(const btVector3& from, const btVector3& to, std::uint32_t mask, BodyId ignore)
        : ClosestConvexResultCallback(from, to), m_mask(mask & CollisionMask::Solid),
          m_ignore(ignore) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        return queryAccepts(proxy, m_mask, m_ignore);
    }
    std::uint32_t m_mask;
    BodyId m_ignore;
};

} // namespace kage::physics
