// The kinematic character controllers of PhysicsWorld: collide-and-slide with convex sweeps of the
// character's capsule. Not btKinematicCharacterController: that one steps with a ghost object's
// pair cache, tunnels through thin walls at speed and jitters on slopes; this one sweeps every
// move, so nothing it collides with is ever skipped, however fast it goes.
//
// One sub-step of one character (positions are the capsule's centre here):
// 1. recover: push out of anything it penetrates (something moved into it, or a teleport);
// 2. grounded: up by the step height, along the wish velocity (sliding), down onto the ground.
//    Where that lands on ground too steep to stand on, the move is redone without stepping up.
//    No ground within reach: it walked off a ledge and falls from the next sub-step on;
// 3. airborne (jumping or falling): gravity, then the whole move slides; a walkable surface met
//    while going down lands it.
// Between any surface and the capsule a gap of kSkin stays, so sweeps start free of contact.

#include "runtime/physics/PhysicsWorld.h"
#include "runtime/physics/internal/WorldImpl.h"

#include <algorithm>
#include <cmath>

namespace kage::physics {

namespace {

constexpr float kSkin = 0.01f;          // metres kept between the capsule and what it touches
constexpr int kMaxSlides = 4;           // sweeps per slide (a corner needs 2, a crease 3)
constexpr float kProbe = 0.02f;         // how far past a ledge's edge the ground is probed
constexpr int kMaxRecover = 4;          // penetration pushes per sub-step
constexpr float kRestTolerance = 1e-3f; // ground gap error left alone (see land)
const glm::vec3 kUp{0.0f, 1.0f, 0.0f};

struct Contact {
    bool hit = false;
    float fraction = 1.0f;
    glm::vec3 normal{0.0f};
    glm::vec3 point{0.0f};
};

/** The deepest penetration of one contact test, as a push out of it. */
struct DeepestContact final : btCollisionWorld::ContactResultCallback {
    DeepestContact(const btCollisionObject* self, std::uint32_t mask, BodyId ignore)
        : m_self(self), m_mask(mask), m_ignore(ignore) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        return queryAccepts(proxy, m_mask, m_ignore);
    }
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
        const btScalar d = cp.getDistance();
        if (d < m_depth) {
            m_depth = d;
            // m_normalWorldOnB points from B to A: out of the other object when we are A.
            const btVector3 n =
                a->getCollisionObject() == m_self ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
            m_push = toGlm(n);
        }
        return 0;
    }
    const btCollisionObject* m_self;
    std::uint32_t m_mask;
    BodyId m_ignore;
    btScalar m_depth = btScalar(kSkin * 0.5f); // closer than this is pushed out to kSkin
    glm::vec3 m_push{0.0f};
};

struct GroundRay final : btCollisionWorld::ClosestRayResultCallback {
    GroundRay(const btVector3& from, const btVector3& to, std::uint32_t mask, BodyId self)
        : ClosestRayResultCallback(from, to), m_mask(mask), m_self(self) {}
    bool needsCollision(btBroadphaseProxy* proxy) const override {
        return queryAccepts(proxy, m_mask, m_self);
    }
    std::uint32_t m_mask;
    BodyId m_self;
};

class Mover {
public:
    Mover(btCollisionWorld& world, CharacterRecord& c, btRigidBody& capsule)
        : m_world(world), m_c(c), m_capsule(capsule),
          m_shape(*static_cast<const btConvexShape*>(capsule.getCollisionShape())) {}

    Contact sweep(const glm::vec3& from, const glm::vec3& to) const {
        Contact result;
        if (from == to) return result;
        const btTransform a(btQuaternion::getIdentity(), toBt(from));
        const btTransform b(btQuaternion::getIdentity(), toBt(to));
        ClosestSweep cb(a.getOrigin(), b.getOrigin(), m_c.desc.collidesWith, m_c.body);
        m_world.convexSweepTest(&m_shape, a, b, cb);
        if (!cb.hasHit()) return result;
        result.hit = true;
        result.fraction = cb.m_closestHitFraction;
        const btScalar length = cb.m_hitNormalWorld.length();
        result.normal = length > btScalar(0) ? toGlm(cb.m_hitNormalWorld / length) : kUp;
        // Bullet's convex-convex casts report the normal the other way round from its casts
        // against triangles; a surface that stops a motion faces against it.
        if (glm::dot(result.normal, to - from) > 0.0f) result.normal = -result.normal;
        result.point = toGlm(cb.m_hitPointWorld);
        return result;
    }

    /** Whether the character can stand where the down sweep touched. A contact on a ledge's edge
     *  has a slanted normal (towards the capsule's axis); the face itself is probed by a short
     *  ray just past the contact, away from the axis. */
    bool walkable(const Contact& contact, const glm::vec3& centre) const {
        if (contact.normal.y >= m_c.cosMaxSlope) return true;
        glm::vec3 out = contact.point - centre;
        out.y = 0.0f;
        const float length = std::sqrt(out.x * out.x + out.z * out.z);
        if (length < 1e-5f) return false;
        const glm::vec3 probe = contact.point + out * (kProbe / length);
        const btVector3 from = toBt(probe + kUp * 0.05f);
        const btVector3 to = toBt(probe - kUp * 0.05f);
        GroundRay ray(from, to, m_c.desc.collidesWith, m_c.body);
        m_world.rayTest(from, to, ray);
        if (!ray.hasHit()) return false;
        const btVector3 n = ray.m_hitNormalWorld.normalized();
        return n.y() >= m_c.cosMaxSlope;
    }

    /** Moves from `p` by `motion`, sliding along what it meets. In walking mode, surfaces too
     *  steep to stand on count as vertical walls (the character does not climb them by sliding);
     *  in the air, meeting walkable ground while going down lands it (`landed`). */
    glm::vec3 slide(glm::vec3 p, glm::vec3 motion, bool walking, bool* landed = nullptr) const {
        glm::vec3 planes[kMaxSlides];
        int planeCount = 0;
        for (int i = 0; i < kMaxSlides; ++i) {
            const float length = glm::length(motion);
            if (length < 1e-6f) break;
            // Swept kSkin further than it goes: a surface just past the end (which a sweep to
            // the end reports as no hit) still gets its gap.
            const float reach = length + kSkin;
            const Contact hit = sweep(p, p + motion * (reach / length));
            if (!hit.hit) {
                p += motion;
                break;
            }
            // Up to the contact, then kSkin off the surface along its normal.
            const float travel = hit.fraction * reach;
            p += motion * (travel / length);
            motion *= std::max(1.0f - travel / length, 0.0f);
            glm::vec3 n = hit.normal;
            if (!walking && landed && n.y >= m_c.cosMaxSlope && motion.y <= 0.0f) {
                *landed = true;
                motion.y = 0.0f;
                walking = true;
            }
            if (walking && n.y < m_c.cosMaxSlope) {
                n.y = 0.0f; // too steep: a wall, neither climbed nor pushed up from
                const float h = glm::length(n);
                if (h < 1e-4f) break;
                n /= h;
            }
            p += n * kSkin;
            motion -= n * glm::dot(motion, n);
            // Two planes met: go along their crease (or stop when it leads back into one).
            for (int k = 0; k < planeCount; ++k)
                if (glm::dot(motion, planes[k]) < 0.0f) {
                    const glm::vec3 crease = glm::cross(planes[k], n);
                    const float c = glm::dot(crease, crease);
                    motion = c < 1e-8f ? glm::vec3(0.0f) : crease * (glm::dot(motion, crease) / c);
                    break;
                }
            planes[planeCount++] = n;
        }
        return p;
    }

    glm::vec3 recover(glm::vec3 p) {
        for (int i = 0; i < kMaxRecover; ++i) {
            place(p);
            DeepestContact cb(&m_capsule, m_c.desc.collidesWith, m_c.body);
            m_world.contactTest(&m_capsule, cb);
            if (cb.m_push == glm::vec3(0.0f)) break;
            p += cb.m_push * (kSkin - static_cast<float>(cb.m_depth));
        }
        return p;
    }

    void place(const glm::vec3& p) {
        m_capsule.setWorldTransform(btTransform(btQuaternion::getIdentity(), toBt(p)));
    }

    /** Grounded move: step up, along, down. */
    glm::vec3 walk(const glm::vec3& p, const glm::vec3& motion) {
        const float step = m_c.desc.stepHeight;
        float rise = 0.0f;
        if (step > 0.0f && motion != glm::vec3(0.0f)) {
            const Contact up = sweep(p, p + kUp * step);
            rise = up.hit ? std::max(up.fraction * step - kSkin, 0.0f) : step;
        }
        const glm::vec3 along = slide(p + kUp * rise, motion, true);
        const float reach = rise + step + kSkin;
        const Contact down = sweep(along, along - kUp * reach);
        if (down.hit && walkable(down, along - kUp * (down.fraction * reach)))
            return land(along, down, reach);
        if (!down.hit) {
            m_c.grounded = false; // walked off a ledge
            return along - kUp * rise;
        }
        // Stepping up put it onto ground too steep to stand on: walk without stepping.
        const glm::vec3 flat = rise > 0.0f ? slide(p, motion, true) : along;
        const float flatReach = step + kSkin;
        const Contact flatDown = rise > 0.0f ? sweep(flat, flat - kUp * flatReach) : down;
        const float usedReach = rise > 0.0f ? flatReach : reach;
        if (flatDown.hit && walkable(flatDown, flat - kUp * (flatDown.fraction * usedReach)))
            return land(flat, flatDown, usedReach);
        m_c.grounded = false;
        return flat;
    }

    glm::vec3 land(const glm::vec3& from, const Contact& down, float reach) {
        m_c.grounded = true;
        m_c.verticalSpeed = 0.0f;
        // Standing still measures the same gap every sub-step, up to the sweep's tolerance:
        // leave it, so a character at rest stays bit-for-bit where it is.
        const float drop = down.fraction * reach - kSkin;
        return std::abs(drop) < kRestTolerance ? from : from - kUp * drop;
    }

    /** Airborne move: the whole motion slides; landing ends the fall. */
    glm::vec3 fly(const glm::vec3& p, const glm::vec3& motion) {
        bool landed = false;
        const glm::vec3 end = slide(p, motion, false, &landed);
        if (landed) {
            m_c.grounded = true;
            m_c.verticalSpeed = 0.0f;
        } else if (m_c.verticalSpeed > 0.0f && end.y - p.y < motion.y * 0.5f) {
            m_c.verticalSpeed = 0.0f; // hit its head
        }
        return end;
    }

private:
    btCollisionWorld& m_world;
    CharacterRecord& m_c;
    btRigidBody& m_capsule;
    const btConvexShape& m_shape;
};

} // namespace

void PhysicsWorld::Impl::moveCharacters(float h) {
    for (auto& c : characters)
        if (c) moveCharacter(*c, h);
}

void PhysicsWorld::Impl::moveCharacter(CharacterRecord& c, float h) {
    btRigidBody& capsule = *rigid(c.body);
    Mover mover(*world, c, capsule);
    const glm::vec3 half = kUp * (c.desc.height * 0.5f);
    const glm::vec3 start = c.feet;
    glm::vec3 p = mover.recover(c.feet + half);
    if (c.jump && c.grounded) {
        c.verticalSpeed = c.desc.jumpSpeed;
        c.grounded = false;
        c.jump = false;
    }
    const glm::vec3 horizontal = c.wish * h;
    if (c.grounded) {
        p = mover.walk(p, horizontal);
    } else {
        c.verticalSpeed += settings.gravity.y * c.desc.gravityScale * h;
        p = mover.fly(p, horizontal + kUp * (c.verticalSpeed * h));
    }
    mover.place(p);
    world->updateSingleAabb(&capsule);
    c.feet = p - half;
    c.velocity = (c.feet - start) / h;
}

CharacterId PhysicsWorld::addCharacter(const CharacterDesc& desc, const glm::vec3& feet) {
    Impl& w = *m_impl;
    w.lastError.clear();
    if (!(desc.radius > 0.0f) || !std::isfinite(desc.height) || !std::isfinite(feet.x) ||
        !std::isfinite(feet.y) || !std::isfinite(feet.z)) {
        w.lastError = "a character needs a radius above 0 and finite numbers";
        return {};
    }
    auto c = std::make_unique<CharacterRecord>();
    c->desc = desc;
    c->desc.height = std::max(desc.height, 2.0f * desc.radius);
    c->desc.stepHeight = std::max(desc.stepHeight, 0.0f);
    c->cosMaxSlope = std::cos(glm::radians(std::clamp(desc.maxSlopeDegrees, 0.0f, 89.0f)));
    c->feet = feet;

    auto record = std::make_unique<BodyRecord>();
    record->kind = ObjectKind::Character;
    record->shape =
        std::make_unique<btCapsuleShape>(desc.radius, c->desc.height - 2.0f * desc.radius);
    btRigidBody::btRigidBodyConstructionInfo info(0.0f, nullptr, record->shape.get());
    info.m_startWorldTransform =
        btTransform(btQuaternion::getIdentity(), toBt(feet + kUp * (c->desc.height * 0.5f)));
    info.m_friction = 0.0f;
    record->body = std::make_unique<btRigidBody>(info);
    record->body->setCollisionFlags(record->body->getCollisionFlags() |
                                    btCollisionObject::CF_KINEMATIC_OBJECT);
    record->body->setActivationState(DISABLE_DEACTIVATION);
    // Everything may see the capsule (triggers, rays, dynamic bodies it pushes); what blocks
    // the character itself is its own sweeps' business (desc.collidesWith).
    c->body = w.insertBody(std::move(record), desc.group, CollisionMask::All);
    w.characters.push_back(std::move(c));
    return {static_cast<std::uint32_t>(w.characters.size())};
}

void PhysicsWorld::removeCharacter(CharacterId character) {
    CharacterRecord* c = m_impl->character(character);
    if (!c) return;
    m_impl->eraseBody(c->body);
    m_impl->characters[character.value - 1].reset();
}

void PhysicsWorld::moveCharacter(CharacterId character, const glm::vec3& desiredHorizontalVelocity,
                                 bool jump) {
    CharacterRecord* c = m_impl->character(character);
    if (!c) return;
    const glm::vec3 v = desiredHorizontalVelocity;
    c->wish = std::isfinite(v.x) && std::isfinite(v.z) ? glm::vec3(v.x, 0.0f, v.z) : glm::vec3(0);
    c->jump = c->jump || jump;
}

void PhysicsWorld::setCharacterPosition(CharacterId character, const glm::vec3& feet) {
    CharacterRecord* c = m_impl->character(character);
    if (!c || !std::isfinite(feet.x) || !std::isfinite(feet.y) || !std::isfinite(feet.z)) return;
    c->feet = feet;
    c->verticalSpeed = 0.0f;
    c->grounded = false;
    btRigidBody& capsule = *m_impl->rigid(c->body);
    const btTransform t(btQuaternion::getIdentity(), toBt(feet + kUp * (c->desc.height * 0.5f)));
    capsule.setWorldTransform(t);
    capsule.setInterpolationWorldTransform(t);
    m_impl->world->updateSingleAabb(&capsule);
}

glm::vec3 PhysicsWorld::position(CharacterId character) const {
    CharacterRecord* c = m_impl->character(character);
    return c ? c->feet : glm::vec3(0.0f);
}

glm::vec3 PhysicsWorld::velocity(CharacterId character) const {
    CharacterRecord* c = m_impl->character(character);
    return c ? c->velocity : glm::vec3(0.0f);
}

bool PhysicsWorld::grounded(CharacterId character) const {
    CharacterRecord* c = m_impl->character(character);
    return c && c->grounded;
}

BodyId PhysicsWorld::characterBody(CharacterId character) const {
    CharacterRecord* c = m_impl->character(character);
    return c ? c->body : BodyId{};
}

} // namespace kage::physics
