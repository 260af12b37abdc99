// Rays and convex sweeps of PhysicsWorld. Every callback filters through queryAccepts, so the
// trigger rule (never hit a trigger volume) and the caster rule hold for all of them.

#include "runtime/physics/PhysicsWorld.h"
#include "runtime/physics/internal/WorldImpl.h"

#include <algorithm>

namespace kage::physics {

namespace {

struct ClosestRay final : btCollisionWorld::ClosestRayResultCallback {
    ClosestRay(const btVector3& from, const btVector3& to, const QueryFilter& f)
        : ClosestRayResultCallback(from, to), m_mask(f.mask & CollisionMask::Solid),
          m_ignore(f.ignore) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        return queryAccepts(proxy, m_mask, m_ignore);
    }
    std::uint32_t m_mask;
    BodyId m_ignore;
};

struct AllRays final : btCollisionWorld::AllHitsRayResultCallback {
    AllRays(const btVector3& from, const btVector3& to, const QueryFilter& f)
        : AllHitsRayResultCallback(from, to), m_mask(f.mask & CollisionMask::Solid),
          m_ignore(f.ignore) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        return queryAccepts(proxy, m_mask, m_ignore);
    }
    std::uint32_t m_mask;
    BodyId m_ignore;
};

glm::vec3 unit(const btVector3& n) {
    const btScalar length = n.length();
    return length > btScalar(0) ? toGlm(n / length) : glm::vec3(0.0f);
}

RayHit closest(const btCollisionWorld& world, const glm::vec3& from, const glm::vec3& to,
               const QueryFilter& filter) {
    ClosestRay cb(toBt(from), toBt(to), filter);
    world.rayTest(cb.m_rayFromWorld, cb.m_rayToWorld, cb);
    if (!cb.hasHit()) return {};
    return {true, BodyId{idOf(cb.m_collisionObject)}, toGlm(cb.m_hitPointWorld),
            unit(cb.m_hitNormalWorld), cb.m_closestHitFraction};
}

SweepHit sweep(const btCollisionWorld& world, const btConvexShape& shape, const glm::vec3& from,
               const glm::vec3& to, const QueryFilter& filter) {
    if (from == to) return {};
    const btTransform a(btQuaternion::getIdentity(), toBt(from));
    const btTransform b(btQuaternion::getIdentity(), toBt(to));
    ClosestSweep cb(a.getOrigin(), b.getOrigin(), filter.mask, filter.ignore);
    world.convexSweepTest(&shape, a, b, cb);
    if (!cb.hasHit()) return {};
    const float f = cb.m_closestHitFraction;
    glm::vec3 normal = unit(cb.m_hitNormalWorld);
    // Convex-convex casts and casts against triangles disagree on the sign; the surface that
    // stopped the sweep faces against it.
    if (glm::dot(normal, to - from) > 0.0f) normal = -normal;
    return {true,
            BodyId{idOf(cb.m_hitCollisionObject)},
            toGlm(cb.m_hitPointWorld),
            normal,
            from + (to - from) * f,
            f};
}

} // namespace

RayHit PhysicsWorld::raycast(const glm::vec3& from, const glm::vec3& to,
                             const QueryFilter& filter) const {
    return closest(*m_impl->world, from, to, filter);
}

std::vector<RayHit> PhysicsWorld::raycastAll(const glm::vec3& from, const glm::vec3& to,
                                             const QueryFilter& filter) const {
    AllRays cb(toBt(from), toBt(to), filter);
    m_impl->world->rayTest(cb.m_rayFromWorld, cb.m_rayToWorld, cb);
    std::vector<RayHit> hits;
    hits.reserve(static_cast<std::size_t>(cb.m_collisionObjects.size()));
    for (int i = 0; i < cb.m_collisionObjects.size(); ++i)
        hits.push_back({true, BodyId{idOf(cb.m_collisionObjects[i])}, toGlm(cb.m_hitPointWorld[i]),
                        unit(cb.m_hitNormalWorld[i]), cb.m_hitFractions[i]});
    std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
        return a.fraction != b.fraction ? a.fraction < b.fraction : a.body < b.body;
    });
    return hits;
}

void PhysicsWorld::raycastBatch(std::span<const Ray> rays, std::span<RayHit> hits) const {
    const std::size_t n = std::min(rays.size(), hits.size());
    const btCollisionWorld& world = *m_impl->world;
    for (std::size_t i = 0; i < n; ++i)
        hits[i] = closest(world, rays[i].from, rays[i].to, rays[i].filter);
}

SweepHit PhysicsWorld::sweepSphere(float radius, const glm::vec3& from, const glm::vec3& to,
                                   const QueryFilter& filter) const {
    const btSphereShape shape(std::max(radius, 1e-3f));
    return sweep(*m_impl->world, shape, from, to, filter);
}

SweepHit PhysicsWorld::sweepCapsule(float radius, float height, const glm::vec3& from,
                                    const glm::vec3& to, const QueryFilter& filter) const {
    const float r = std::max(radius, 1e-3f);
    const btCapsuleShape shape(r, std::max(height - 2.0f * r, 0.0f));
    return sweep(*m_impl->world, shape, from, to, filter);
}

} // namespace kage::physics
