// Trigger volumes of PhysicsWorld: ghost boxes. The broadphase keeps each ghost's candidate pairs
// (bounds overlapping); the dispatcher skips them (skipTriggerPairs: no contacts are made for
// them), and after each sub-step every candidate is tested exactly where it stands.

#include "runtime/physics/PhysicsWorld.h"
#include "runtime/physics/internal/WorldImpl.h"

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>

#include <algorithm>
#include <cmath>

namespace kage::physics {

namespace {

/** Whether two convex shapes overlap now (GJK, EPA for the depth: what Bullet's convex-convex
 *  narrow phase runs, without its persistent manifold, whose old points outlive the overlap). */
bool overlapping(const btCollisionObject& a, const btCollisionObject& b) {
    const btCollisionShape* sa = a.getCollisionShape();
    const btCollisionShape* sb = b.getCollisionShape();
    if (!sa->isConvex() || !sb->isConvex()) return false;
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver depth;
    btGjkPairDetector gjk(static_cast<const btConvexShape*>(sa),
                          static_cast<const btConvexShape*>(sb), &simplex, &depth);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = a.getWorldTransform();
    input.m_transformB = b.getWorldTransform();
    btPointCollector result;
    gjk.getClosestPoints(input, result, nullptr);
    return result.m_hasResult && result.m_distance < btScalar(0);
}

} // namespace

void skipTriggerPairs(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                      const btDispatcherInfo& info) {
    const auto* a = static_cast<const btCollisionObject*>(pair.m_pProxy0->m_clientObject);
    const auto* b = static_cast<const btCollisionObject*>(pair.m_pProxy1->m_clientObject);
    if (kindOf(a) == ObjectKind::Trigger || kindOf(b) == ObjectKind::Trigger) return;
    btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

void PhysicsWorld::Impl::updateTriggers(int substep) {
    for (std::size_t t = 0; t < triggers.size(); ++t) {
        TriggerRecord* record = triggers[t].get();
        if (!record) continue;
        btPairCachingGhostObject* ghost = record->ghost.get();
        record->scratch.clear();
        btBroadphasePairArray& pairs = ghost->getOverlappingPairCache()->getOverlappingPairArray();
        for (int i = 0; i < pairs.size(); ++i) {
            const auto* a =
                static_cast<const btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
            const auto* b =
                static_cast<const btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
            const btCollisionObject* other = a == ghost ? b : a;
            if (kindOf(other) != ObjectKind::Trigger && overlapping(*ghost, *other))
                record->scratch.push_back({idOf(other)});
        }
        std::vector<BodyId>& now = record->scratch;
        std::sort(now.begin(), now.end());
        now.erase(std::unique(now.begin(), now.end()), now.end());
        const TriggerId id{static_cast<std::uint32_t>(t + 1)};
        // One merge walk over the two sorted sets: events come out in body id order.
        auto before = record->inside.begin();
        auto after = now.begin();
        while (before != record->inside.end() || after != now.end()) {
            if (after == now.end() || (before != record->inside.end() && *before < *after)) {
                events.push_back({id, *before++, TriggerEventKind::Leave, substep});
            } else if (before == record->inside.end() || *after < *before) {
                events.push_back({id, *after++, TriggerEventKind::Enter, substep});
            } else {
                ++before;
                ++after;
            }
        }
        record->inside.swap(now);
    }
}

TriggerId PhysicsWorld::addTrigger(const TriggerDesc& desc) {
    Impl& w = *m_impl;
    w.lastError.clear();
    const glm::vec3 e = desc.extents;
    if (!std::isfinite(e.x) || !std::isfinite(e.y) || !std::isfinite(e.z) ||
        !std::isfinite(desc.position.x) || !std::isfinite(desc.position.y) ||
        !std::isfinite(desc.position.z)) {
        w.lastError = "a trigger volume needs finite extents and position";
        return {};
    }
    auto record = std::make_unique<TriggerRecord>();
    record->shape = std::make_unique<btBoxShape>(toBt(glm::max(glm::abs(e), glm::vec3(1e-3f))));
    // The box margin is inside the extents for boxes, so the volume is exactly the half-size.
    record->ghost = std::make_unique<btPairCachingGhostObject>();
    btPairCachingGhostObject* ghost = record->ghost.get();
    ghost->setCollisionShape(record->shape.get());
    ghost->setWorldTransform(btTransform(toBt(glm::normalize(desc.rotation)), toBt(desc.position)));
    ghost->setCollisionFlags(ghost->getCollisionFlags() |
                             btCollisionObject::CF_NO_CONTACT_RESPONSE);
    const TriggerId id{static_cast<std::uint32_t>(w.triggers.size() + 1)};
    ghost->setUserIndex(static_cast<int>(id.value));
    ghost->setUserIndex2(static_cast<int>(ObjectKind::Trigger));
    w.world->addCollisionObject(ghost, static_cast<int>(CollisionMask::Trigger),
                                static_cast<int>(desc.detects & CollisionMask::Solid));
    w.triggers.push_back(std::move(record));
    return id;
}

void PhysicsWorld::removeTrigger(TriggerId trigger) {
    TriggerRecord* r = m_impl->trigger(trigger);
    if (!r) return;
    m_impl->world->removeCollisionObject(r->ghost.get());
    m_impl->triggers[trigger.value - 1].reset();
}

void PhysicsWorld::setTriggerTransform(TriggerId trigger, const glm::vec3& position,
                                       const glm::quat& rotation) {
    TriggerRecord* r = m_impl->trigger(trigger);
    if (!r) return;
    r->ghost->setWorldTransform(btTransform(toBt(glm::normalize(rotation)), toBt(position)));
    m_impl->world->updateSingleAabb(r->ghost.get());
}

const std::vector<TriggerEvent>& PhysicsWorld::triggerEvents() const {
    return m_impl->events;
}

std::vector<BodyId> PhysicsWorld::overlaps(TriggerId trigger) const {
    TriggerRecord* r = m_impl->trigger(trigger);
    return r ? r->inside : std::vector<BodyId>{};
}

} // namespace kage::physics
