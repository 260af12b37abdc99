#include "runtime/gameplay/PhysicsSystem.h"

#include "runtime/core/Log.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/geometry/Mesh.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/io/Project.h"
#include "runtime/physics/Components.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Scene.h"

#include <algorithm>
#include <vector>

namespace kage::gameplay {

namespace {

/** One entity the physics knows: its components, what was made of them, and its Transform as
 *  the system last saw or wrote it (a difference at the next step is an edit from outside). */
struct Tracked {
    std::uint64_t serial = 0;
    scene::Entity* entity = nullptr;
    scene::Component* transform = nullptr;
    physics::RigidBody* rigidBody = nullptr;
    physics::Character* character = nullptr;
    physics::TriggerVolume* volume = nullptr;
    physics::BodyId body{};
    physics::CharacterId characterId{};
    physics::TriggerId trigger{};
    bool dynamic = false;
    glm::vec3 position{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
};

/** The property indices of the Transform type, looked up once per load. */
struct TransformIndices {
    int position = -1;
    int rotation = -1;
    int scale = -1;
};

} // namespace

struct PhysicsSystem::Impl {
    scene::EntityManager* entities = nullptr;
    const io::PackageFileSystem* files = nullptr;
    const scene::SceneDescription* scene = nullptr;
    TransformIndices transform;
    std::uint64_t generation = ~std::uint64_t(0);
    std::vector<Tracked> tracked;      // by serial (entities are created in serial order)
    std::vector<std::size_t> dynamics; // indices into tracked: dynamic bodies and characters
    std::map<std::uint32_t, std::size_t> byBody;    // body id → tracked index
    std::map<std::uint32_t, std::size_t> byTrigger; // trigger id → tracked index
    physics::PhysicsWorldComponent* settings = nullptr;
    // Each mesh file imported once; a file that does not import is remembered as null.
    std::map<std::string, std::shared_ptr<const geometry::Mesh>, std::less<>> meshes;

    physics::PhysicsWorld* world = nullptr;

    /** Makes the entities that came since the last sync their bodies, removes those of the
     *  entities that went. Problems go to `diagnostics` at load, to the log while playing. */
    void sync(core::Diagnostics* diagnostics);
    void make(Tracked& t, core::Diagnostics* diagnostics);
    void unmake(Tracked& t);
    void index();
    /** Teleports what was edited from outside, remakes what changed its shape. */
    void readTransforms();
    /** Moved dynamic bodies and characters into their Transforms. */
    void writeTransforms();
    std::shared_ptr<const geometry::Mesh> meshOf(const scene::Entity& entity,
                                                 core::Diagnostics* diagnostics);
    void report(const scene::Entity& entity, const std::string& message,
                core::Diagnostics* diagnostics) const;

    const Tracked* find(std::uint64_t serial) const {
        auto it = std::lower_bound(tracked.begin(), tracked.end(), serial,
                                   [](const Tracked& t, std::uint64_t s) { return t.serial < s; });
        return it != tracked.end() && it->serial == serial ? &*it : nullptr;
    }
    /** The entity behind a record, checked against the live set when entities came or went
     *  since the last sync (a destroyed entity is never handed out). */
    scene::Entity* live(const Tracked& t) const {
        if (!entities || entities->generation() == generation) return t.entity;
        for (scene::Entity* e : entities->entities())
            if (e->serial() == t.serial) return e;
        return nullptr;
    }
};

namespace {

core::SourceLocation whereIs(const scene::SceneDescription* scene, const scene::Entity& entity) {
    if (!scene) return {};
    const scene::SceneEntity* description = scene->find(entity.name());
    return description ? description->where : core::SourceLocation{scene->path, 1, 1};
}

template <class T> const T& transformValue(const Tracked& t, int index) {
    return std::get<T>(t.transform->get(index));
}

/** The gravity of the world: the PhysicsWorld component, else the project's setting, else the
 *  default. */
physics::WorldSettings worldSettings(scene::WorldContext& world,
                                     const physics::PhysicsWorldComponent* component,
                                     core::Diagnostics& diagnostics) {
    if (component) return component->settings;
    physics::WorldSettings settings;
    if (auto text = world.project.setting("gravity")) {
        std::string error;
        auto value = core::parseValue(core::PropertyKind::Vec3, *text, &error);
        if (value)
            settings.gravity = std::get<glm::vec3>(*value);
        else
            diagnostics.error({world.project.file, 1, 1}, "setting `gravity`: " + error);
    }
    return settings;
}

} // namespace

PhysicsSystem::PhysicsSystem()
    : m_world(std::make_unique<physics::PhysicsWorld>()), m_impl(std::make_unique<Impl>()) {
    m_impl->world = m_world.get();
}

PhysicsSystem::~PhysicsSystem() = default;

void PhysicsSystem::load(scene::WorldContext& world, core::Diagnostics& diagnostics) {
    clear();
    Impl& s = *m_impl;
    s.entities = &world.entities;
    s.files = &world.files;
    s.scene = &world.scene;
    if (const scene::ComponentType* t =
            world.entities.registries().componentTypes.find("Transform"))
        s.transform = {t->propertyIndex("position"), t->propertyIndex("rotation"),
                       t->propertyIndex("scale")};
    for (scene::Entity* e : world.entities.entities())
        if (auto* c = e->find<physics::PhysicsWorldComponent>(); c && e->isPrimary()) {
            s.settings = c;
            break;
        }
    // The world is made with the settings; sync() keeps following the component after that.
    m_world =
        std::make_unique<physics::PhysicsWorld>(worldSettings(world, s.settings, diagnostics));
    s.world = m_world.get();
    s.sync(&diagnostics);
}

void PhysicsSystem::clear() {
    m_impl = std::make_unique<Impl>();
    m_world = std::make_unique<physics::PhysicsWorld>();
    m_impl->world = m_world.get();
}

std::shared_ptr<const geometry::Mesh> PhysicsSystem::Impl::meshOf(const scene::Entity& entity,
                                                                  core::Diagnostics* diagnostics) {
    Impl& s = *this;
    const scene::Component* mesh = entity.componentOfType("Mesh");
    const int index = mesh ? mesh->type().propertyIndex("mesh") : -1;
    const auto* asset = index < 0 ? nullptr : std::get_if<core::AssetPath>(&mesh->get(index));
    const std::string message = "`" + entity.name() + ".RigidBody`: shape `mesh` ";
    if (!asset || asset->path.empty()) {
        report(entity, message + "needs the entity's Mesh component with a `mesh`", diagnostics);
        return nullptr;
    }
    auto [it, added] = s.meshes.try_emplace(asset->path);
    if (added) {
        core::Diagnostics imported;
        std::string error;
        if (auto file = s.files ? s.files->tryResolve(asset->path, &error) : std::nullopt) {
            if (auto m = geometry::importMesh(*file, imported, asset->path))
                it->second = std::make_shared<const geometry::Mesh>(std::move(*m));
        }
        if (!it->second)
            report(entity,
                   message + "cannot read `" + asset->path + "`" +
                       (error.empty() ? "" : ": " + error) +
                       (imported.empty() ? "" : " (" + imported.toString() + ")"),
                   diagnostics);
    }
    return it->second;
}

void PhysicsSystem::Impl::report(const scene::Entity& entity, const std::string& message,
                                 core::Diagnostics* diagnostics) const {
    core::SourceLocation where = whereIs(scene, entity);
    if (diagnostics)
        diagnostics->error(where, message);
    else // during play: logged, never fatal
        core::log(core::LogLevel::Warning, "physics", where.toString() + ": " + message);
}

void PhysicsSystem::Impl::make(Tracked& t, core::Diagnostics* diagnostics) {
    Impl& s = *this;
    t.position = transformValue<glm::vec3>(t, s.transform.position);
    t.rotation = transformValue<glm::quat>(t, s.transform.rotation);
    t.scale = transformValue<glm::vec3>(t, s.transform.scale);
    if (t.character) {
        physics::CharacterDesc desc = t.character->desc;
        desc.group = t.entity->find<PlayerController>() ? physics::CollisionGroup::Player
                                                        : physics::CollisionGroup::Guard;
        t.characterId = world->addCharacter(desc, t.position);
        if (!t.characterId)
            report(*t.entity, "`" + t.entity->name() + ".Character`: " + world->lastError(),
                   diagnostics);
        t.body = t.characterId ? world->characterBody(t.characterId) : physics::BodyId{};
        t.dynamic = true;
        t.character->rebuild = false;
    } else if (t.rigidBody) {
        const physics::RigidBody& r = *t.rigidBody;
        std::shared_ptr<const geometry::Mesh> mesh;
        if (r.shape == physics::BodyShape::Mesh && !(mesh = meshOf(*t.entity, diagnostics))) {
            t.rigidBody->rebuild = false;
            return;
        }
        t.body = world->addBody({.shape = r.shape,
                                 .extents = r.extents,
                                 .mesh = mesh.get(),
                                 .mass = r.mass,
                                 .friction = r.friction,
                                 .restitution = r.restitution,
                                 .group = r.group,
                                 .position = t.position,
                                 .rotation = t.rotation,
                                 .scale = t.scale});
        if (!t.body)
            report(*t.entity, "`" + t.entity->name() + ".RigidBody`: " + world->lastError(),
                   diagnostics);
        t.dynamic = t.body && r.mass > 0.0f;
        t.rigidBody->rebuild = false;
    }
    if (t.volume) {
        t.trigger = world->addTrigger({.extents = t.volume->extents,
                                       .position = t.position,
                                       .rotation = t.rotation,
                                       .detects = t.volume->detects()});
        t.volume->rebuild = false;
    }
}

void PhysicsSystem::Impl::unmake(Tracked& t) {
    if (t.characterId)
        world->removeCharacter(t.characterId);
    else if (t.body)
        world->removeBody(t.body);
    if (t.trigger) world->removeTrigger(t.trigger);
    t.body = {};
    t.characterId = {};
    t.trigger = {};
    t.dynamic = false;
}

void PhysicsSystem::Impl::sync(core::Diagnostics* diagnostics) {
    Impl& s = *this;
    if (!s.entities || s.generation == s.entities->generation()) return;
    std::vector<Tracked> next;
    std::size_t old = 0;
    s.settings = nullptr;
    for (scene::Entity* e : s.entities->entities()) {
        if (e->isPrimary() && !s.settings) s.settings = e->find<physics::PhysicsWorldComponent>();
        // Entities are listed in creation order, which is serial order: records merge in step.
        while (old < s.tracked.size() && s.tracked[old].serial < e->serial())
            unmake(s.tracked[old++]);
        if (old < s.tracked.size() && s.tracked[old].serial == e->serial()) {
            next.push_back(s.tracked[old++]);
            continue;
        }
        Tracked t;
        t.serial = e->serial();
        t.entity = e;
        t.transform = e->componentOfType("Transform");
        t.character = e->find<physics::Character>();
        t.rigidBody = t.character ? nullptr : e->find<physics::RigidBody>();
        t.volume = e->find<physics::TriggerVolume>();
        if (!t.transform || (!t.character && !t.rigidBody && !t.volume)) continue;
        make(t, diagnostics);
        next.push_back(t);
    }
    while (old < s.tracked.size())
        unmake(s.tracked[old++]);
    s.tracked = std::move(next);
    index();
    s.generation = s.entities->generation();
}

void PhysicsSystem::Impl::readTransforms() {
    Impl& s = *this;
    bool remade = false;
    for (Tracked& t : s.tracked) {
        const glm::vec3& position = transformValue<glm::vec3>(t, s.transform.position);
        const glm::quat& rotation = transformValue<glm::quat>(t, s.transform.rotation);
        const glm::vec3& scale = transformValue<glm::vec3>(t, s.transform.scale);
        const bool rebuild = (t.rigidBody && t.rigidBody->rebuild) ||
                             (t.character && t.character->rebuild) ||
                             (t.volume && t.volume->rebuild) || (scale != t.scale && !t.character);
        if (rebuild) {
            unmake(t);
            make(t, nullptr);
            remade = true;
            continue;
        }
        // A character's rotation is the player system's (its facing), not the capsule's.
        const bool moved = position != t.position || (!t.character && rotation != t.rotation);
        t.rotation = rotation;
        if (!moved) continue;
        t.position = position;
        if (t.characterId)
            world->setCharacterPosition(t.characterId, position);
        else if (t.body)
            world->setTransform(t.body, position, rotation);
        if (t.trigger) world->setTriggerTransform(t.trigger, position, rotation);
    }
    if (remade) index(); // ids changed: the lookups follow
}

void PhysicsSystem::Impl::index() {
    dynamics.clear();
    byBody.clear();
    byTrigger.clear();
    for (std::size_t i = 0; i < tracked.size(); ++i) {
        const Tracked& t = tracked[i];
        if (t.dynamic) dynamics.push_back(i);
        if (t.body) byBody[t.body.value] = i;
        if (t.trigger) byTrigger[t.trigger.value] = i;
    }
}

void PhysicsSystem::Impl::writeTransforms() {
    Impl& s = *this;
    for (std::size_t i : s.dynamics) {
        Tracked& t = s.tracked[i];
        if (t.characterId) {
            const glm::vec3 feet = world->position(t.characterId);
            if (feet == t.position) continue;
            t.position = feet;
            t.transform->set(s.transform.position, feet);
            continue;
        }
        // A sleeping body has not moved since it fell asleep: nothing to write.
        if (world->sleeping(t.body)) continue;
        const glm::vec3 position = world->position(t.body);
        const glm::quat rotation = world->rotation(t.body);
        if (position != t.position) {
            t.position = position;
            t.transform->set(s.transform.position, position);
        }
        if (rotation != t.rotation) {
            t.rotation = rotation;
            t.transform->set(s.transform.rotation, rotation);
        }
    }
}

void PhysicsSystem::step(scene::WorldContext& world) {
    Impl& s = *m_impl;
    if (!s.entities) return;
    s.sync(nullptr);
    if (s.settings && s.settings->settings.gravity != m_world->settings().gravity)
        m_world->setGravity(s.settings->settings.gravity);
    s.readTransforms();
    m_world->step(float(world.fixedStep));
    s.writeTransforms();
}

physics::BodyId PhysicsSystem::bodyOf(const scene::Entity& entity) const {
    const Tracked* t = m_impl->find(entity.serial());
    return t ? t->body : physics::BodyId{};
}

physics::CharacterId PhysicsSystem::characterOf(const scene::Entity& entity) const {
    const Tracked* t = m_impl->find(entity.serial());
    return t ? t->characterId : physics::CharacterId{};
}

physics::TriggerId PhysicsSystem::triggerOf(const scene::Entity& entity) const {
    const Tracked* t = m_impl->find(entity.serial());
    return t ? t->trigger : physics::TriggerId{};
}

scene::Entity* PhysicsSystem::entityOf(physics::BodyId body) const {
    auto it = m_impl->byBody.find(body.value);
    return it == m_impl->byBody.end() ? nullptr : m_impl->live(m_impl->tracked[it->second]);
}

scene::Entity* PhysicsSystem::entityOfTrigger(physics::TriggerId trigger) const {
    auto it = m_impl->byTrigger.find(trigger.value);
    return it == m_impl->byTrigger.end() ? nullptr : m_impl->live(m_impl->tracked[it->second]);
}

} // namespace kage::gameplay
