#pragma once

// Bare Bullet doing the work of kage::physics::PhysicsWorld on a world described as data: the
// peer the physics benchmarks measure Kage against (tests/bench/PhysicsSystemBench.cpp). The
// same shapes, filters and solver settings; characters run the same moves (penetration recovery
// by contact test, step-up, collide-and-slide and step-down convex sweeps, the ground probe ray
// on ledges) and triggers the same pair processing (ghost candidates, exact GJK overlap, sorted
// enter/leave diff). What it leaves out is Kage: ids, records, glm conversions, event lists and
// (for the system benchmark) the components. Both physics benchmarks (PhysicsBench.cpp,
// PhysicsSystemBench.cpp) measure against it.

#include "runtime/geometry/Mesh.h"
#include "runtime/physics/PhysicsWorld.h"

#include <BulletCollision/CollisionDispatch/btGhostObject.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <vector>

namespace kage::bench {

using namespace kage::physics;

/** A tiny deterministic generator (the same world for both sides). */
struct Lcg {
    std::uint32_t s = 12345;
    float next() {
        s = s * 1664525u + 1013904223u;
        return float(s >> 8) / float(1u << 24);
    }
    float range(float a, float b) { return a + (b - a) * next(); }
};

constexpr float kTick = 1.0f / 60.0f;

// ---------------------------------------------------------------------------------------------
// The world, as data both sides build from.

struct CharacterSpec {
    glm::vec3 feet;
    float speed, phase;
    CollisionGroup group;
};

struct Spec {
    std::vector<BodyDesc> statics, dynamics;
    std::vector<TriggerDesc> triggers;
    std::vector<CharacterSpec> characters;
    std::vector<Ray> rays; // casters are characters: filter.ignore filled per world
    std::vector<int> rayCaster;
    std::vector<std::unique_ptr<geometry::Mesh>> meshes;
};

inline glm::vec3 wish(const CharacterSpec& c, int tick) {
    const float t = float(tick) * kTick * 0.5f + c.phase;
    return {c.speed * std::cos(t), 0, c.speed * std::sin(t)};
}

enum BareKind : int { kStatic = 0, kDynamic = 1, kCharacter = 2, kTrigger = 3 };

struct BareFilter final : btOverlapFilterCallback {
    bool needBroadphaseCollision(btBroadphaseProxy* a, btBroadphaseProxy* b) const override {
        if (!(a->m_collisionFilterGroup & b->m_collisionFilterMask) ||
            !(b->m_collisionFilterGroup & a->m_collisionFilterMask))
            return false;
        const int ka = static_cast<btCollisionObject*>(a->m_clientObject)->getUserIndex2();
        const int kb = static_cast<btCollisionObject*>(b->m_clientObject)->getUserIndex2();
        if (ka == kDynamic || kb == kDynamic) return ka != kTrigger || kb != kTrigger;
        return (ka == kTrigger && kb == kCharacter) || (ka == kCharacter && kb == kTrigger);
    }
};

inline void bareNear(btBroadphasePair& pair, btCollisionDispatcher& d,
                     const btDispatcherInfo& info) {
    if (static_cast<btCollisionObject*>(pair.m_pProxy0->m_clientObject)->getUserIndex2() ==
            kTrigger ||
        static_cast<btCollisionObject*>(pair.m_pProxy1->m_clientObject)->getUserIndex2() ==
            kTrigger)
        return;
    btCollisionDispatcher::defaultNearCallback(pair, d, info);
}

inline btVector3 bt(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

/** Sweeps and rays that skip triggers, objects outside the mask and one object. */
struct BareSweep final : btCollisionWorld::ClosestConvexResultCallback {
    BareSweep(const btVector3& a, const btVector3& b, int mask, const btCollisionObject* self)
        : ClosestConvexResultCallback(a, b), m_self(self) {
        m_collisionFilterMask = mask;
    }
    bool needsCollision(btBroadphaseProxy* p) const override {
        const auto* o = static_cast<const btCollisionObject*>(p->m_clientObject);
        return (p->m_collisionFilterGroup & m_collisionFilterMask) && o != m_self &&
               o->getUserIndex2() != kTrigger;
    }
    const btCollisionObject* m_self;
};

struct BareRay final : btCollisionWorld::ClosestRayResultCallback {
    BareRay(const btVector3& a, const btVector3& b, int mask, const btCollisionObject* self)
        : ClosestRayResultCallback(a, b), m_self(self) {
        m_collisionFilterMask = mask;
    }
    bool needsCollision(btBroadphaseProxy* p) const override {
        const auto* o = static_cast<const btCollisionObject*>(p->m_clientObject);
        return (p->m_collisionFilterGroup & m_collisionFilterMask) && o != m_self &&
               o->getUserIndex2() != kTrigger;
    }
    const btCollisionObject* m_self;
};

struct BareDeepest final : btCollisionWorld::ContactResultCallback {
    BareDeepest(const btCollisionObject* self, int mask) : m_self(self) {
        m_collisionFilterMask = mask;
    }
    bool needsCollision(btBroadphaseProxy* p) const override {
        const auto* o = static_cast<const btCollisionObject*>(p->m_clientObject);
        return (p->m_collisionFilterGroup & m_collisionFilterMask) && o != m_self &&
               o->getUserIndex2() != kTrigger;
    }
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
        if (cp.getDistance() < m_depth) {
            m_depth = cp.getDistance();
            m_push = a->getCollisionObject() == m_self ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
            m_found = true;
        }
        return 0;
    }
    const btCollisionObject* m_self;
    btScalar m_depth = 0.005f;
    btVector3 m_push{0, 0, 0};
    bool m_found = false;
};

struct BareCharacter {
    btRigidBody* body = nullptr;
    btCapsuleShape* shape = nullptr;
    btVector3 centre;
    float half = 0.9f, step = 0.35f, cosSlope = std::cos(glm::radians(50.0f)), vy = 0;
    bool grounded = false;
    int mask = int(CollisionMask::World | CollisionMask::Player | CollisionMask::Guard);
};

struct BareTrigger {
    btPairCachingGhostObject* ghost = nullptr;
    std::vector<int> inside, now;
};

class BareSide {
public:
    explicit BareSide(const Spec& s);
    ~BareSide();
    void step(const Spec& s, int tick);
    int castRays(const Spec& s);
    float playerX() const { return m_characters[0].centre.x(); }
    std::size_t events = 0;

private:
    btRigidBody* addBody(const BodyDesc& d, int id);
    void move(BareCharacter& c, const btVector3& wish, float h);
    bool sweep(const BareCharacter& c, const btVector3& a, const btVector3& b, float& f,
               btVector3& n, btVector3& point) const;
    btVector3 slide(const BareCharacter& c, btVector3 p, btVector3 m, bool walking,
                    bool* landed) const;
    bool walkable(const BareCharacter& c, const btVector3& n, const btVector3& point,
                  const btVector3& centre) const;
    void triggers();

    btDefaultCollisionConfiguration m_config;
    btCollisionDispatcher m_dispatcher{&m_config};
    btDbvtBroadphase m_broadphase;
    btSequentialImpulseConstraintSolver m_solver;
    BareFilter m_filter;
    btGhostPairCallback m_ghostPairs;
    std::unique_ptr<btDiscreteDynamicsWorld> m_world;
    std::vector<std::unique_ptr<btCollisionShape>> m_shapes;
    std::vector<std::unique_ptr<btTriangleIndexVertexArray>> m_arrays;
    std::vector<std::vector<float>> m_vertices;
    std::vector<std::vector<int>> m_indices;
    std::vector<std::unique_ptr<btCollisionObject>> m_objects;
    std::vector<BareCharacter> m_characters;
    std::vector<BareTrigger> m_triggers;
};

inline BareSide::BareSide(const Spec& s) {
    m_broadphase.getOverlappingPairCache()->setInternalGhostPairCallback(&m_ghostPairs);
    m_broadphase.getOverlappingPairCache()->setOverlapFilterCallback(&m_filter);
    m_dispatcher.setNearCallback(&bareNear);
    m_world = std::make_unique<btDiscreteDynamicsWorld>(&m_dispatcher, &m_broadphase, &m_solver,
                                                        &m_config);
    m_world->setGravity(btVector3(0, -9.81f, 0));
    m_world->setForceUpdateAllAabbs(false);
    int id = 1;
    for (const BodyDesc& d : s.statics)
        addBody(d, id++);
    for (const BodyDesc& d : s.dynamics)
        addBody(d, id++);
    int tid = 1;
    for (const TriggerDesc& d : s.triggers) {
        auto box = std::make_unique<btBoxShape>(bt(d.extents));
        auto ghost = std::make_unique<btPairCachingGhostObject>();
        ghost->setCollisionShape(box.get());
        const glm::quat q = glm::normalize(d.rotation);
        ghost->setWorldTransform(btTransform(btQuaternion(q.x, q.y, q.z, q.w), bt(d.position)));
        ghost->setCollisionFlags(ghost->getCollisionFlags() |
                                 btCollisionObject::CF_NO_CONTACT_RESPONSE);
        ghost->setUserIndex(tid++);
        ghost->setUserIndex2(kTrigger);
        m_world->addCollisionObject(ghost.get(), int(CollisionMask::Trigger),
                                    int(CollisionMask::Solid));
        m_triggers.push_back({ghost.get(), {}, {}});
        m_shapes.push_back(std::move(box));
        m_objects.push_back(std::move(ghost));
    }
    for (const CharacterSpec& cs : s.characters) {
        BareCharacter c;
        auto shape = std::make_unique<btCapsuleShape>(0.3f, 1.2f);
        c.shape = shape.get();
        c.centre = bt(cs.feet) + btVector3(0, c.half, 0);
        btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
        info.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), c.centre);
        info.m_friction = 0;
        auto body = std::make_unique<btRigidBody>(info);
        body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
        body->setActivationState(DISABLE_DEACTIVATION);
        body->setUserIndex(id++);
        body->setUserIndex2(kCharacter);
        m_world->addRigidBody(body.get(), int(CollisionMask::of(cs.group)),
                              int(CollisionMask::All));
        c.body = body.get();
        m_characters.push_back(c);
        m_shapes.push_back(std::move(shape));
        m_objects.push_back(std::move(body));
    }
}

inline BareSide::~BareSide() {
    for (auto& o : m_objects) {
        if (auto* rb = btRigidBody::upcast(o.get()))
            m_world->removeRigidBody(rb);
        else
            m_world->removeCollisionObject(o.get());
    }
    m_objects.clear();
    m_world.reset();
}

inline btRigidBody* BareSide::addBody(const BodyDesc& d, int id) {
    std::unique_ptr<btCollisionShape> shape;
    const glm::vec3 sc = d.scale;
    switch (d.shape) {
    case BodyShape::Box:
        shape = std::make_unique<btBoxShape>(bt(d.extents * sc));
        break;
    case BodyShape::Sphere:
        shape = std::make_unique<btSphereShape>(d.extents.x * std::max({sc.x, sc.y, sc.z}));
        break;
    case BodyShape::Capsule:
        shape = std::make_unique<btCapsuleShape>(d.extents.x,
                                                 std::max(2 * d.extents.y - 2 * d.extents.x, 0.0f));
        break;
    case BodyShape::Mesh:
        if (d.mass > 0) {
            auto hull = std::make_unique<btConvexHullShape>();
            for (const glm::vec3& p : d.mesh->positions)
                hull->addPoint(bt(p * sc), false);
            hull->setMargin(0.01f);
            hull->recalcLocalAabb();
            hull->optimizeConvexHull();
            if (hull->getNumPoints() > 64) {
                hull->setMargin(0);
                btShapeHull reduced(hull.get());
                reduced.buildHull(0);
                auto small = std::make_unique<btConvexHullShape>();
                for (int i = 0; i < reduced.numVertices(); ++i)
                    small->addPoint(reduced.getVertexPointer()[i], false);
                small->setMargin(0.01f);
                small->recalcLocalAabb();
                hull = std::move(small);
            }
            shape = std::move(hull);
        } else {
            std::vector<float>& v = m_vertices.emplace_back();
            for (const glm::vec3& p : d.mesh->positions)
                v.insert(v.end(), {p.x * sc.x, p.y * sc.y, p.z * sc.z});
            std::vector<int>& ix =
                m_indices.emplace_back(d.mesh->indices.begin(), d.mesh->indices.end());
            auto arrays = std::make_unique<btTriangleIndexVertexArray>(
                int(ix.size() / 3), ix.data(), int(3 * sizeof(int)), int(v.size() / 3), v.data(),
                int(3 * sizeof(float)));
            shape = std::make_unique<btBvhTriangleMeshShape>(arrays.get(), true);
            m_arrays.push_back(std::move(arrays));
        }
        break;
    }
    btVector3 inertia(0, 0, 0);
    if (d.mass > 0) shape->calculateLocalInertia(d.mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(d.mass, nullptr, shape.get(), inertia);
    const glm::quat q = glm::normalize(d.rotation);
    info.m_startWorldTransform = btTransform(btQuaternion(q.x, q.y, q.z, q.w), bt(d.position));
    info.m_friction = d.friction;
    info.m_restitution = d.restitution;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(id);
    body->setUserIndex2(d.mass > 0 ? kDynamic : kStatic);
    m_world->addRigidBody(body.get(), int(CollisionMask::of(d.group)), int(d.collidesWith));
    btRigidBody* raw = body.get();
    m_shapes.push_back(std::move(shape));
    m_objects.push_back(std::move(body));
    return raw;
}

inline bool BareSide::sweep(const BareCharacter& c, const btVector3& a, const btVector3& b,
                            float& f, btVector3& n, btVector3& point) const {
    if (a == b) return false;
    BareSweep cb(a, b, c.mask, c.body);
    m_world->convexSweepTest(c.shape, btTransform(btQuaternion::getIdentity(), a),
                             btTransform(btQuaternion::getIdentity(), b), cb);
    if (!cb.hasHit()) return false;
    f = cb.m_closestHitFraction;
    const btScalar length = cb.m_hitNormalWorld.length();
    n = length > 0 ? cb.m_hitNormalWorld / length : btVector3(0, 1, 0);
    if (n.dot(b - a) > 0) n = -n;
    point = cb.m_hitPointWorld;
    return true;
}

inline bool BareSide::walkable(const BareCharacter& c, const btVector3& n, const btVector3& point,
                               const btVector3& centre) const {
    if (n.y() >= c.cosSlope) return true;
    btVector3 out = point - centre;
    out.setY(0);
    if (out.length() < 1e-5f) return false;
    const btVector3 probe = point + out * (0.02f / out.length());
    const btVector3 from = probe + btVector3(0, 0.05f, 0), to = probe - btVector3(0, 0.05f, 0);
    BareRay ray(from, to, c.mask, c.body);
    m_world->rayTest(from, to, ray);
    return ray.hasHit() && ray.m_hitNormalWorld.normalized().y() >= c.cosSlope;
}

inline btVector3 BareSide::slide(const BareCharacter& c, btVector3 p, btVector3 m, bool walking,
                                 bool* landed) const {
    btVector3 planes[4];
    int count = 0;
    for (int i = 0; i < 4; ++i) {
        const float length = m.length();
        if (length < 1e-6f) break;
        const float reach = length + 0.01f;
        float f;
        btVector3 n, point;
        if (!sweep(c, p, p + m * (reach / length), f, n, point)) {
            p += m;
            break;
        }
        const float travel = f * reach;
        p += m * (travel / length);
        m *= std::max(1.0f - travel / length, 0.0f);
        if (!walking && landed && n.y() >= c.cosSlope && m.y() <= 0) {
            *landed = true;
            m.setY(0);
            walking = true;
        }
        if (walking && n.y() < c.cosSlope) {
            n.setY(0);
            if (n.length() < 1e-4f) break;
            n.normalize();
        }
        p += n * 0.01f;
        m -= n * m.dot(n);
        for (int k = 0; k < count; ++k)
            if (m.dot(planes[k]) < 0) {
                const btVector3 crease = planes[k].cross(n);
                const float cc = crease.dot(crease);
                m = cc < 1e-8f ? btVector3(0, 0, 0) : crease * (m.dot(crease) / cc);
                break;
            }
        planes[count++] = n;
    }
    return p;
}

inline void BareSide::move(BareCharacter& c, const btVector3& wish, float h) {
    const btVector3 up(0, 1, 0);
    btVector3 p = c.centre;
    for (int i = 0; i < 4; ++i) { // recover
        c.body->setWorldTransform(btTransform(btQuaternion::getIdentity(), p));
        BareDeepest cb(c.body, c.mask);
        m_world->contactTest(c.body, cb);
        if (!cb.m_found) break;
        p += cb.m_push * (0.01f - cb.m_depth);
    }
    const btVector3 motion = wish * h;
    float f;
    btVector3 n, point;
    if (c.grounded) { // step up, along, down
        float rise = 0;
        if (!motion.isZero())
            rise = sweep(c, p, p + up * c.step, f, n, point) ? std::max(f * c.step - 0.01f, 0.0f)
                                                             : c.step;
        const btVector3 along = slide(c, p + up * rise, motion, true, nullptr);
        const float reach = rise + c.step + 0.01f;
        const bool ground = sweep(c, along, along - up * reach, f, n, point);
        if (ground && walkable(c, n, point, along - up * (f * reach))) {
            const float drop = f * reach - 0.01f;
            p = std::abs(drop) < 1e-3f ? along : along - up * drop;
            c.vy = 0;
        } else if (!ground) {
            c.grounded = false;
            p = along - up * rise;
        } else {
            c.grounded = false;
            float r2 = reach; // without a step-up the first down sweep stands
            bool flatGround = true;
            if (rise > 0) {
                p = slide(c, p, motion, true, nullptr);
                r2 = c.step + 0.01f;
                flatGround = sweep(c, p, p - up * r2, f, n, point);
            } else {
                p = along;
            }
            if (flatGround && walkable(c, n, point, p - up * (f * r2))) {
                const float drop = f * r2 - 0.01f;
                p = std::abs(drop) < 1e-3f ? p : p - up * drop;
                c.grounded = true;
                c.vy = 0;
            }
        }
    } else {
        c.vy += -9.81f * h;
        bool landed = false;
        p = slide(c, p, motion + up * (c.vy * h), false, &landed);
        if (landed) {
            c.grounded = true;
            c.vy = 0;
        }
    }
    c.centre = p;
    c.body->setWorldTransform(btTransform(btQuaternion::getIdentity(), p));
    m_world->updateSingleAabb(c.body);
}

inline bool bareOverlap(const btCollisionObject& a, const btCollisionObject& b) {
    if (!b.getCollisionShape()->isConvex()) return false;
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa;
    btGjkPairDetector gjk(static_cast<const btConvexShape*>(a.getCollisionShape()),
                          static_cast<const btConvexShape*>(b.getCollisionShape()), &simplex, &epa);
    btGjkPairDetector::ClosestPointInput in;
    in.m_transformA = a.getWorldTransform();
    in.m_transformB = b.getWorldTransform();
    btPointCollector out;
    gjk.getClosestPoints(in, out, nullptr);
    return out.m_hasResult && out.m_distance < 0;
}

inline void BareSide::triggers() {
    for (BareTrigger& t : m_triggers) {
        t.now.clear();
        btBroadphasePairArray& pairs =
            t.ghost->getOverlappingPairCache()->getOverlappingPairArray();
        for (int i = 0; i < pairs.size(); ++i) {
            auto* a = static_cast<btCollisionObject*>(pairs[i].m_pProxy0->m_clientObject);
            auto* b = static_cast<btCollisionObject*>(pairs[i].m_pProxy1->m_clientObject);
            btCollisionObject* other = a == t.ghost ? b : a;
            if (bareOverlap(*t.ghost, *other)) t.now.push_back(other->getUserIndex());
        }
        std::sort(t.now.begin(), t.now.end());
        std::vector<int> changed;
        std::set_symmetric_difference(t.inside.begin(), t.inside.end(), t.now.begin(), t.now.end(),
                                      std::back_inserter(changed));
        events += changed.size();
        t.inside.swap(t.now);
    }
}

inline void BareSide::step(const Spec& s, int tick) {
    for (std::size_t i = 0; i < m_characters.size(); ++i) {
        const glm::vec3 w = wish(s.characters[i], tick);
        move(m_characters[i], btVector3(w.x, 0, w.z), kTick);
    }
    m_world->stepSimulation(kTick, 0, kTick);
    triggers();
}

inline int BareSide::castRays(const Spec& s) {
    int hits = 0;
    for (std::size_t i = 0; i < s.rays.size(); ++i) {
        const Ray& r = s.rays[i];
        const btVector3 a = bt(r.from), b = bt(r.to);
        BareRay cb(a, b, int(r.filter.mask), m_characters[s.rayCaster[i]].body);
        m_world->rayTest(a, b, cb);
        hits += cb.hasHit();
    }
    return hits;
}

} // namespace kage::bench
