#include "runtime/engine/Engine.h"

#include "runtime/ai/Agent.h"
#include "runtime/ai/Library.h"
#include "runtime/ai/Module.h"
#include "runtime/ai/TableSet.h"
#include "runtime/audio/Module.h"
#include "runtime/core/Profile.h"
#include "runtime/core/Text.h"
#include "runtime/gameplay/Module.h"
#include "runtime/geometry/MeshImport.h"
#include "runtime/physics/Module.h"
#include "runtime/render/Module.h"
#include "runtime/scene/CoreTypes.h"
#include "runtime/scene/ProjectContext.h"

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

std::string PlayReport::toJson() const {
    std::string json = "{";
    json += "\"project\":" + core::jsonQuote(project);
    json += ",\"scene\":" + core::jsonQuote(scene);
    json += ",\"entities\":" + std::to_string(entities);
    json += ",\"primary_entities\":" + std::to_string(primaryEntities);
    json += ",\"ticks\":" + std::to_string(ticks);
    json += ",\"seconds\":" + core::formatNumber(seconds);
    json += ",\"components\":{";
    bool first = true;
    for (const auto& [type, count] : components) {
        json += (first ? "" : ",") + core::jsonQuote(type) + ":" + std::to_string(count);
        first = false;
    }
    json += "},\"agents\":{";
    first = true;
    for (const auto& [name, state] : agents) {
        json += (first ? "" : ",") + core::jsonQuote(name) + ":" + core::jsonQuote(state);
        first = false;
    }
    json += "},\"errors\":[";
    first = true;
    for (const core::Diagnostic& d : errors) {
        json += (first ? "" : ",") + core::jsonQuote(d.toString());
        first = false;
    }
    json += "]}";
    return json;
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
    m_entities->clear();
    m_scene = scene;
    m_entities->instantiate(m_scene, diagnostics);
    checkMeshAssets(diagnostics);
    m_ticks = 0;
    m_accumulator = 0;
    connectAgents(diagnostics);
    if (diagnostics.errorCount() > errorsBefore) {
        m_entities->clear();
        return false;
    }
    return true;
}

void Engine::checkMeshAssets(core::Diagnostics& diagnostics) const {
    std::set<std::string> checked;
    for (const scene::Entity* entity : m_entities->entities()) {
        const scene::Component* mesh = entity->componentOfType("Mesh");
        if (!mesh) continue;
        for (const char* name : {"mesh", "lod1Mesh", "lod2Mesh", "lod3Mesh"}) {
            int index = mesh->type().propertyIndex(name);
            const auto* asset =
                index < 0 ? nullptr : std::get_if<core::AssetPath>(&mesh->get(index));
            if (!asset || asset->path.empty() || !checked.insert(asset->path).second) continue;
            // A missing file was reported by the scene check; only files that exist are read.
            if (auto file = m_files.tryResolve(asset->path, nullptr))
                geometry::importMesh(*file, diagnostics, asset->path);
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

void Engine::connectAgents(core::Diagnostics& diagnostics) {
    // Each agent's table is a package path: compile each file once and share it.
    const ai::Library& library = m_registries->extension<ai::Library>();
    ai::TableCatalog catalog;
    std::map<std::string, std::shared_ptr<const ai::TableSet>> compiled;
    for (scene::Component* component : agents()) {
        auto* agent = static_cast<ai::Agent*>(component);
        scene::Entity* entity = &agent->entity();
        const std::string& table = agent->value<core::AssetPath>("table").path;
        if (table.empty()) continue;
        const scene::SceneEntity* description = m_scene.find(entity->name());
        core::SourceLocation where =
            description ? description->where : core::SourceLocation{m_scene.path, 1, 1};
        std::string error;
        auto file = m_files.tryResolve(table, &error);
        if (!file) {
            diagnostics.error(where,
                              "`" + entity->name() + "." + agent->name() + ".table`: " + error);
            continue;
        }
        auto& tables = compiled[*file];
        if (!tables) {
            auto set = ai::TableSet::compile(*file, catalog, library, diagnostics);
            if (!set) continue;
            tables = std::make_shared<const ai::TableSet>(std::move(*set));
        }
        agent->setTables(tables, diagnostics);
    }
}

void Engine::step() {
    // input → gameplay → physics → triggers → AI → audio → particles; systems join as they arrive.
    m_entities->beginTick();
    // Entities created or destroyed by the agents settle at endTick: the list holds meanwhile.
    for (scene::Component* agent : agents())
        static_cast<ai::Agent*>(agent)->update(fixedStep());
    m_entities->endTick();
    ++m_ticks;
}

const std::vector<scene::Component*>& Engine::agents() {
    if (m_agentsGeneration == m_entities->generation()) return m_agents;
    m_agents.clear();
    for (scene::Entity* entity : m_entities->entities())
        for (const auto& component : entity->components())
            if (dynamic_cast<ai::Agent*>(component.get())) m_agents.push_back(component.get());
    m_agentsGeneration = m_entities->generation();
    return m_agents;
}

PlayReport Engine::report() const {
    PlayReport report;
    report.project = m_project.name;
    report.scene = m_scene.path;
    report.ticks = m_ticks;
    report.seconds = simulatedSeconds();
    report.components = m_entities->componentCounts();
    for (const scene::Entity* e : m_entities->entities()) {
        ++report.entities;
        if (e->isPrimary()) ++report.primaryEntities;
        for (const auto& component : e->components())
            if (auto* agent = dynamic_cast<const ai::Agent*>(component.get());
                agent && agent->brain())
                report.agents[e->name()] = agent->currentState();
    }
    return report;
}

} // namespace kage::engine
