#include "runtime/physics/PhysicsWorld.h"

#include "runtime/geometry/Mesh.h"
#include "runtime/physics/internal/WorldImpl.h"

#include <BulletCollision/CollisionShapes/btShapeHull.h>

#include <algorithm>
#include <cmath>

namespace kage::physics {

namespace {

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::quat& q) {
    return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

btTransform transformOf(const glm::vec3& position, const glm::quat& rotation) {
    return btTransform(toBt(glm::normalize(rotation)), toBt(position));
}

// Hulls with more corners than this are reduced (btShapeHull: the support points in 42
// directions), which keeps GJK fast for a dense mesh at the cost of a slightly smaller hull.
constexpr int kMaxHullPoints = 64;
// Bullet grows a hull by its margin (0.04 by default: 4 cm on a 30 cm rock); 1 cm keeps GJK
// robust and the piece the size it is drawn.
constexpr float kHullMargin = 0.01f;

std::unique_ptr<btCollisionShape> makeHull(const geometry::Mesh& mesh, const glm::vec3& scale) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const glm::vec3& p : mesh.positions)
        hull->addPoint(toBt(p * scale), false);
    hull->setMargin(kHullMargin);
    hull->recalcLocalAabb();
    hull->optimizeConvexHull();
    if (hull->getNumPoints() <= kMaxHullPoints) return hull;
    // Support points of the hull itself, without margin (the new hull adds its own).
    hull->setMargin(0.0f);
    btShapeHull reduced(hull.get());
    reduced.buildHull(0.0f);
    auto small = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < reduced.numVertices(); ++i)
        small->addPoint(reduced.getVertexPointer()[i], false);
    small->setMargin(kHullMargin);
    small->recalcLocalAabb();
    return small;
}

/** The shape of `desc`, or null with `error` set. Triangle meshes copy their arrays into `r`. */
std::unique_ptr<btCollisionShape> makeShape(const BodyDesc& desc, BodyRecord& r,
                                            std::string& error) {
    const glm::vec3 s = glm::abs(desc.scale);
    switch (desc.shape) {
    case BodyShape::Box:
        return std::make_unique<btBoxShape>(toBt(glm::max(desc.extents * s, glm::vec3(1e-3f))));
    case BodyShape::Sphere:
        return std::make_unique<btSphereShape>(
            std::max(desc.extents.x * std::max({s.x, s.y, s.z}), 1e-3f));
    case BodyShape::Capsule: {
        const float radius = std::max(desc.extents.x * std::max(s.x, s.z), 1e-3f);
        const float cylinder = std::max(2.0f * desc.extents.y * s.y - 2.0f * radius, 0.0f);
        return std::make_unique<btCapsuleShape>(radius, cylinder);
    }
    case BodyShape::Mesh:
        break;
    }
    if (!desc.mesh || desc.mesh->empty()) {
        error = "a body of shape mesh needs a mesh with triangles";
        return nullptr;
    }
    const geometry::Mesh& mesh = *desc.mesh;
    for (std::uint32_t index : mesh.indices)
        if (index >= mesh.positions.size()) {
            error = "the mesh has an index past its vertices";
            return nullptr;
        }
    for (const glm::vec3& p : mesh.positions)
        if (!finite(p)) {
            error = "the mesh has a non-finite vertex";
            return nullptr;
        }
    if (desc.mass > 0.0f) return makeHull(mesh, desc.scale);
    r.vertices.reserve(mesh.positions.size() * 3);
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 q = p * desc.scale;
        r.vertices.insert(r.vertices.end(), {q.x, q.y, q.z});
    }
    r.indices.assign(mesh.indices.begin(), mesh.indices.end());
    r.meshArrays = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangleCount()), r.indices.data(), int(3 * sizeof(int)),
        static_cast<int>(mesh.positions.size()), r.vertices.data(), int(3 * sizeof(btScalar)));
    return std::make_unique<btBvhTriangleMeshShape>(r.meshArrays.get(), true);
}

} // namespace

PhysicsWorld::Impl::Impl(const WorldSettings& s) : settings(s) {
    settings.substeps = std::clamp(settings.substeps, 1, 16);
    broadphase.getOverlappingPairCache()->setInternalGhostPairCallback(&ghostPairs);
    broadphase.getOverlappingPairCache()->setOverlapFilterCallback(&filter);
    dispatcher.setNearCallback(&skipTriggerPairs);
    world = std::make_unique<btDiscreteDynamicsWorld>(&dispatcher, &broadphase, &solver,
                                                      &configuration);
    world->setGravity(toBt(settings.gravity));
    world->getSolverInfo().m_numIterations = std::max(settings.solverIterations, 1);
    // Static and sleeping objects keep their bounds; moved ones are refreshed where they move.
    world->setForceUpdateAllAabbs(false);
}

PhysicsWorld::Impl::~Impl() {
    for (auto& t : triggers)
        if (t) world->removeCollisionObject(t->ghost.get());
    for (auto& b : bodies)
        if (b) world->removeRigidBody(b->body.get());
    triggers.clear();
    characters.clear();
    bodies.clear();
    world.reset();
}

BodyRecord* PhysicsWorld::Impl::body(BodyId id) const {
    return id.value >= 1 && id.value <= bodies.size() ? bodies[id.value - 1].get() : nullptr;
}

btRigidBody* PhysicsWorld::Impl::rigid(BodyId id) const {
    BodyRecord* r = body(id);
    return r ? r->body.get() : nullptr;
}

TriggerRecord* PhysicsWorld::Impl::trigger(TriggerId id) const {
    return id.value >= 1 && id.value <= triggers.size() ? triggers[id.value - 1].get() : nullptr;
}

CharacterRecord* PhysicsWorld::Impl::character(CharacterId id) const {
    return id.value >= 1 && id.value <= characters.size() ? characters[id.value - 1].get()
                                                          : nullptr;
}

BodyId PhysicsWorld::Impl::insertBody(std::unique_ptr<BodyRecord> record, CollisionGroup group,
                                      std::uint32_t mask) {
    const BodyId id{static_cast<std::uint32_t>(bodies.size() + 1)};
    btRigidBody* rb = record->body.get();
    rb->setUserIndex(static_cast<int>(id.value));
    rb->setUserIndex2(static_cast<int>(record->kind));
    world->addRigidBody(rb, static_cast<int>(CollisionMask::of(group)), static_cast<int>(mask));
    bodies.push_back(std::move(record));
    return id;
}

void PhysicsWorld::Impl::eraseBody(BodyId id) {
    BodyRecord* r = body(id);
    if (!r) return;
    world->removeRigidBody(r->body.get());
    bodies[id.value - 1].reset();
}

PhysicsWorld::PhysicsWorld(const WorldSettings& settings)
    : m_impl(std::make_unique<Impl>(settings)) {}

PhysicsWorld::~PhysicsWorld() = default;

const WorldSettings& PhysicsWorld::settings() const {
    return m_impl->settings;
}

void PhysicsWorld::setGravity(const glm::vec3& gravity) {
    m_impl->settings.gravity = gravity;
    m_impl->world->setGravity(toBt(gravity));
}

void PhysicsWorld::step(float dt) {
    Impl& w = *m_impl;
    w.events.clear();
    if (!(dt > 0.0f) || !std::isfinite(dt)) return;
    const int n = w.settings.substeps;
    const float h = dt / static_cast<float>(n);
    for (int i = 0; i < n; ++i) {
        w.moveCharacters(h);
        // maxSubSteps 0: exactly one internal step of h, no accumulator and no interpolation.
        w.world->stepSimulation(h, 0, h);
        w.updateTriggers(i);
        ++w.substeps;
    }
    for (auto& c : w.characters)
        if (c) c->jump = false;
}

std::uint64_t PhysicsWorld::substepCount() const {
    return m_impl->substeps;
}

BodyId PhysicsWorld::addBody(const BodyDesc& desc) {
    Impl& w = *m_impl;
    w.lastError.clear();
    if (!finite(desc.position) || !finite(desc.rotation) || !finite(desc.scale) ||
        !finite(desc.extents) || !std::isfinite(desc.mass) || desc.mass < 0.0f) {
        w.lastError = "a body needs finite numbers and a mass of at least 0";
        return {};
    }
    auto record = std::make_unique<BodyRecord>();
    record->shape = makeShape(desc, *record, w.lastError);
    if (!record->shape) return {};
    const bool dynamic = desc.mass > 0.0f;
    record->kind = dynamic ? ObjectKind::Dynamic : ObjectKind::Static;
    btVector3 inertia(0, 0, 0);
    if (dynamic) record->shape->calculateLocalInertia(desc.mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(dynamic ? desc.mass : 0.0f, nullptr,
                                                  record->shape.get(), inertia);
    info.m_startWorldTransform = transformOf(desc.position, desc.rotation);
    info.m_friction = desc.friction;
    info.m_restitution = desc.restitution;
    info.m_linearDamping = desc.linearDamping;
    info.m_angularDamping = desc.angularDamping;
    record->body = std::make_unique<btRigidBody>(info);
    return w.insertBody(std::move(record), desc.group, desc.collidesWith);
}

void PhysicsWorld::removeBody(BodyId body) {
    BodyRecord* r = m_impl->body(body);
    if (r && r->kind != ObjectKind::Character) m_impl->eraseBody(body);
}

bool PhysicsWorld::contains(BodyId body) const {
    return m_impl->body(body) != nullptr;
}

bool PhysicsWorld::isDynamic(BodyId body) const {
    BodyRecord* r = m_impl->body(body);
    return r && r->kind == ObjectKind::Dynamic;
}

glm::vec3 PhysicsWorld::position(BodyId body) const {
    btRigidBody* rb = m_impl->rigid(body);
    return rb ? toGlm(rb->getWorldTransform().getOrigin()) : glm::vec3(0.0f);
}

glm::quat PhysicsWorld::rotation(BodyId body) const {
    btRigidBody* rb = m_impl->rigid(body);
    return rb ? toGlm(rb->getWorldTransform().getRotation()) : glm::quat(1, 0, 0, 0);
}

glm::vec3 PhysicsWorld::linearVelocity(BodyId body) const {
    btRigidBody* rb = m_impl->rigid(body);
    return rb ? toGlm(rb->getLinearVelocity()) : glm::vec3(0.0f);
}

glm::vec3 PhysicsWorld::angularVelocity(BodyId body) const {
    btRigidBody* rb = m_impl->rigid(body);
    return rb ? toGlm(rb->getAngularVelocity()) : glm::vec3(0.0f);
}

void PhysicsWorld::setTransform(BodyId body, const glm::vec3& position, const glm::quat& rotation) {
    BodyRecord* r = m_impl->body(body);
    if (!r || r->kind == ObjectKind::Character || !finite(position) || !finite(rotation)) return;
    const btTransform t = transformOf(position, rotation);
    r->body->setWorldTransform(t);
    r->body->setInterpolationWorldTransform(t);
    if (r->kind == ObjectKind::Dynamic) r->body->activate(true);
    m_impl->world->updateSingleAabb(r->body.get());
}

void PhysicsWorld::setLinearVelocity(BodyId body, const glm::vec3& velocity) {
    BodyRecord* r = m_impl->body(body);
    if (!r || r->kind != ObjectKind::Dynamic || !finite(velocity)) return;
    r->body->setLinearVelocity(toBt(velocity));
    r->body->activate(true);
}

void PhysicsWorld::applyImpulse(BodyId body, const glm::vec3& impulse) {
    BodyRecord* r = m_impl->body(body);
    if (!r || r->kind != ObjectKind::Dynamic || !finite(impulse)) return;
    r->body->applyCentralImpulse(toBt(impulse));
    r->body->activate(true);
}

void PhysicsWorld::applyImpulse(BodyId body, const glm::vec3& impulse,
                                const glm::vec3& worldPoint) {
    BodyRecord* r = m_impl->body(body);
    if (!r || r->kind != ObjectKind::Dynamic || !finite(impulse) || !finite(worldPoint)) return;
    const btVector3 relative = toBt(worldPoint) - r->body->getCenterOfMassPosition();
    r->body->applyImpulse(toBt(impulse), relative);
    r->body->activate(true);
}

bool PhysicsWorld::sleeping(BodyId body) const {
    btRigidBody* rb = m_impl->rigid(body);
    return rb && rb->getActivationState() == ISLAND_SLEEPING;
}

const std::string& PhysicsWorld::lastError() const {
    return m_impl->lastError;
}

} // namespace kage::physics
