#include "runtime/engine/Engine.h"

#include "runtime/engine/ParticleStage.h"

#include "runtime/ai/Agent.h"
#include "runtime/ai/AgentSystem.h"
#include "runtime/ai/Library.h"
#include "runtime/ai/Module.h"
#include "runtime/ai/TableSet.h"
#include "runtime/audio/Module.h"
#include "runtime/core/Profile.h"
#include "runtime/core/Text.h"
#include "runtime/gameplay/Components.h"
#include "runtime/gameplay/InputSystem.h"
#include "runtime/gameplay/Module.h"
#include "runtime/gameplay/PhysicsSystem.h"
#include "runtime/gameplay/PlayerSystem.h"
#include "runtime/gameplay/RulesSystem.h"
#include "runtime/gameplay/TriggerSystem.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/physics/Module.h"
#include "runtime/render/Components.h"
#include "runtime/render/Module.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/ProjectContext.h"

#include <algorithm>
#include <cstdio>
#include <set>

namespace kage::engine {

void registerBuiltinModules(scene::Registries& registries) {
    scene::registerCoreTypes(registries);
    render::registerModule(registries);
    audio::registerModule(registries);
    physics::registerModule(registries);
    gameplay::registerModule(registries);
    ai::registerModule(registries);
}

namespace {

std::string jsonVec3(const glm::vec3& v) {
    return "[" + core::formatFloat(v.x) + "," + core::formatFloat(v.y) + "," +
           core::formatFloat(v.z) + "]";
}

template <class List, class Item>
std::string jsonList(const List& list, Item item, char open = '[', char close = ']') {
    std::string json(1, open);
    bool first = true;
    for (const auto& element : list) {
        json += (first ? "" : ",") + item(element);
        first = false;
    }
    return json + close;
}

/** 64-bit FNV-1a over raw bytes: stable across runs and machines of one byte order. */
void fnv1a(std::uint64_t& hash, const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
        hash ^= bytes[i];
        hash *= 1099511628211ull;
    }
}

void fnv1a(std::uint64_t& hash, const std::string& text) {
    fnv1a(hash, text.data(), text.size());
    fnv1a(hash, "", 1);
}

} // namespace

std::string PlayReport::toJson() const {
    std::string json = "{";
    json += "\"project\":" + core::jsonQuote(project);
    json += ",\"scene\":" + core::jsonQuote(scene);
    json += ",\"entities\":" + std::to_string(entities);
    json += ",\"primary_entities\":" + std::to_string(primaryEntities);
    json += ",\"ticks\":" + std::to_string(ticks);
    json += ",\"seconds\":" + core::formatNumber(seconds);
    json += ",\"seed\":" + std::to_string(seed);
    json +=
        ",\"components\":" +
        jsonList(
            components,
            [](const auto& c) { return core::jsonQuote(c.first) + ":" + std::to_string(c.second); },
            '{', '}');
    if (player.present)
        json += ",\"player\":{\"name\":" + core::jsonQuote(player.name) +
                ",\"position\":" + jsonVec3(player.position) +
                ",\"health\":" + core::formatFloat(player.health) +
                ",\"dead\":" + (player.dead ? "true" : "false") + "}";
    else
        json += ",\"player\":null";
    json += ",\"agents\":" + jsonList(
                                 agents,
                                 [](const AgentState& a) {
                                     return core::jsonQuote(a.name) +
                                            ":{\"state\":" + core::jsonQuote(a.state) +
                                            ",\"position\":" + jsonVec3(a.position) + "}";
                                 },
                                 '{', '}');
    json += ",\"triggers\":" + jsonList(triggers, [](const gameplay::TriggerRecord& t) {
                return "{\"tick\":" + std::to_string(t.tick) +
                       ",\"trigger\":" + core::jsonQuote(t.trigger) +
                       ",\"event\":" + core::jsonQuote(t.event) +
                       ",\"entity\":" + core::jsonQuote(t.entity) + "}";
            });
    json += ",\"pickups\":" +
            jsonList(pickups, [](const std::string& p) { return core::jsonQuote(p); });
    json += ",\"score\":{\"points\":" + std::to_string(score.points) +
            ",\"pickups\":" + std::to_string(score.pickups) +
            ",\"detections\":" + std::to_string(score.detections) +
            ",\"alerts\":" + std::to_string(score.alerts) +
            ",\"kills\":" + std::to_string(score.kills) + ",\"awards\":" +
            jsonList(score.awards, [](const std::string& a) { return core::jsonQuote(a); }) + "}";
    json += ",\"ended\":" + (ended ? core::jsonQuote(*ended) : std::string("null"));
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
    json += ",\"hash\":" + core::jsonQuote(hex);
    json += ",\"errors\":" + jsonList(errors, [](const core::Diagnostic& d) {
                return core::jsonQuote(d.toString());
            });
    return json + "}";
}

Engine::Engine()
    : m_registries(std::make_unique<scene::Registries>()),
      m_templates(std::make_unique<scene::TemplateLibrary>(*m_registries)),
      m_entities(std::make_unique<scene::EntityManager>(*m_registries, *m_templates)) {}

Engine::~Engine() {
    // Entities first: their components may refer to the registries' types.
    m_entities.reset();
}

bool loadProjectContext(const std::string& project, io::Project& out, scene::Registries& registries,
                        scene::TemplateLibrary& templates, core::Diagnostics& diagnostics) {
    return scene::loadProjectContext(project, registerBuiltinModules, out, registries, templates,
                                     diagnostics);
}

bool checkProject(const std::string& project, const std::string& scenePath,
                  core::Diagnostics& diagnostics) {
    Engine engine;
    return engine.loadProject(project, scenePath, diagnostics);
}

bool Engine::loadProject(const std::string& project, const std::string& scenePath,
                         core::Diagnostics& diagnostics) {
    core::ScopedTimer timer("engine.load");
    int before = diagnostics.errorCount();
    auto scene = scene::checkProject(project, scenePath, registerBuiltinModules, m_project,
                                     *m_registries, *m_templates, diagnostics);
    if (!scene) return false;
    m_files = m_project.fileSystem();
    return instantiate(*scene, before, diagnostics);
}

bool Engine::loadScene(const scene::SceneDescription& scene, core::Diagnostics& diagnostics) {
    int before = diagnostics.errorCount();
    scene::checkScene(scene, *m_templates, &m_files, diagnostics);
    if (diagnostics.errorCount() > before) return false;
    return instantiate(scene, before, diagnostics);
}

bool Engine::instantiate(const scene::SceneDescription& scene, int errorsBefore,
                         core::Diagnostics& diagnostics) {
    for (const auto& system : m_systems)
        system->clear();
    m_entities->clear();
    m_scene = scene;
    m_session = {};
    m_ticks = 0;
    m_accumulator = 0;
    m_hash = 14695981039346656037ull;
    m_hashedTriggers = 0;
    m_entities->instantiate(m_scene, diagnostics);
    checkMeshAssets(diagnostics);
    if (diagnostics.errorCount() == errorsBefore) {
        makeSystems();
        scene::WorldContext world = worldContext();
        for (const auto& system : m_systems)
            system->load(world, diagnostics);
    }
    if (diagnostics.errorCount() > errorsBefore) {
        for (const auto& system : m_systems)
            system->clear();
        m_entities->clear();
        return false;
    }
    return true;
}

void Engine::checkMeshAssets(core::Diagnostics& diagnostics) const {
    std::set<std::string> checked;
    for (const scene::Entity* entity : m_entities->entities()) {
        const auto* mesh = entity->find<render::MeshComponent>();
        if (!mesh) continue;
        std::vector<const std::string*> files{&mesh->mesh};
        for (const render::LodLevel& lod : mesh->lods)
            files.push_back(&lod.mesh);
        for (const std::string* path : files) {
            if (path->empty() || !checked.insert(*path).second) continue;
            // A missing file was reported by the scene check; only files that exist are read.
            if (auto file = m_files.tryResolve(*path, nullptr))
                geometry::importMesh(*file, diagnostics, *path);
        }
    }
}

void Engine::tick(double dt) {
    m_accumulator += dt;
    // At most a quarter second of catch-up per call, so a stall does not spiral.
    int budget = int(0.25 / fixedStep()) + 1;
    while (m_accumulator >= fixedStep() && budget-- > 0) {
        step();
        m_accumulator -= fixedStep();
    }
    if (budget <= 0) m_accumulator = 0;
}

void Engine::makeSystems() {
    m_systems.clear();
    // input → gameplay → physics → triggers → AI → audio → particles (Engine.h).
    auto input = std::make_unique<gameplay::InputSystem>(m_session);
    m_input = input.get();
    m_systems.push_back(std::move(input));
    auto physics = std::make_unique<gameplay::PhysicsSystem>();
    m_physics = physics.get();
    m_systems.push_back(std::make_unique<gameplay::PlayerSystem>(m_session, *physics));
    m_systems.push_back(std::make_unique<gameplay::RulesSystem>(m_session, m_statisticsFile));
    m_systems.push_back(std::move(physics));
    m_systems.push_back(std::make_unique<gameplay::TriggerSystem>(m_session, *m_physics));
    m_systems.push_back(std::make_unique<ai::AgentSystem>());
    // audio: joins with the sound work.
    auto particles = std::make_unique<ParticleStage>();
    m_particles = particles.get();
    m_systems.push_back(std::move(particles));
}

const render::ParticleWorld* Engine::particles() const {
    return m_particles ? &m_particles->particles() : nullptr;
}

scene::WorldContext Engine::worldContext() {
    return {*m_entities, m_files, m_project, m_scene, fixedStep(), m_ticks, m_seed};
}

void Engine::step() {
    m_entities->beginTick();
    m_session.noises.clear();
    scene::WorldContext world = worldContext();
    for (const auto& system : m_systems)
        system->step(world);
    m_entities->endTick();
    hashStep();
    ++m_ticks;
}

void Engine::hashStep() {
    fnv1a(m_hash, &m_ticks, sizeof m_ticks);
    // Every entity with a Transform, in entity order (entityStates() without its copies).
    for (const scene::Entity* e : m_entities->entities()) {
        const auto* t = e->find<scene::Transform>();
        if (!t) continue;
        fnv1a(m_hash, e->name());
        fnv1a(m_hash, &t->position, sizeof t->position);
        fnv1a(m_hash, &t->rotation, sizeof t->rotation);
    }
    for (; m_hashedTriggers < m_session.triggerLog.size(); ++m_hashedTriggers) {
        const gameplay::TriggerRecord& t = m_session.triggerLog[m_hashedTriggers];
        fnv1a(m_hash, t.trigger);
        fnv1a(m_hash, t.event);
        fnv1a(m_hash, t.entity);
    }
    for (const gameplay::NoiseEvent& n : m_session.noises) {
        fnv1a(m_hash, n.source);
        fnv1a(m_hash, &n.position, sizeof n.position);
        fnv1a(m_hash, &n.loudness, sizeof n.loudness);
    }
    if (m_session.ended) fnv1a(m_hash, *m_session.ended);
}

std::vector<EntityState> Engine::entityStates() const {
    std::vector<EntityState> states;
    for (const scene::Entity* e : m_entities->entities()) {
        const auto* t = e->find<scene::Transform>();
        if (!t) continue;
        states.push_back({e->name(), t->position, t->rotation});
    }
    return states;
}

std::vector<AgentState> Engine::agentStates() const {
    std::vector<AgentState> states;
    for (const scene::Entity* e : m_entities->entities()) {
        const auto* agent = e->find<ai::Agent>();
        if (!agent || !agent->brain()) continue;
        AgentState state{e->name(), agent->currentState(), agent->previousState(),
                         agent->globalState(), glm::vec3(0.0f)};
        state.position = scene::positionOf(*e);
        states.push_back(std::move(state));
    }
    std::sort(states.begin(), states.end(),
              [](const AgentState& a, const AgentState& b) { return a.name < b.name; });
    return states;
}

PlayerState Engine::playerState() const {
    PlayerState player;
    const scene::Entity* e = gameplay::findPlayer(*m_entities);
    if (!e) return player;
    player.present = true;
    player.name = e->name();
    player.position = scene::positionOf(*e);
    if (const auto* health = e->find<gameplay::Health>()) {
        player.health = health->health;
        player.maxHealth = health->maxHealth;
        player.dead = health->dead();
    }
    return player;
}

PlayReport Engine::report() const {
    PlayReport report;
    report.project = m_project.name;
    report.scene = m_scene.path;
    report.ticks = m_ticks;
    report.seconds = simulatedSeconds();
    report.seed = m_seed;
    report.components = m_entities->componentCounts();
    for (const scene::Entity* e : m_entities->entities()) {
        ++report.entities;
        if (e->isPrimary()) ++report.primaryEntities;
    }
    report.player = playerState();
    report.agents = agentStates();
    report.triggers = m_session.triggerLog;
    report.pickups = m_session.pickups;
    report.score = m_session.score;
    report.ended = m_session.ended;
    report.hash = m_hash;
    return report;
}

} // namespace kage::engine
