#include "runtime/ai/AgentSystem.h"

#include "runtime/ai/Agent.h"
#include "runtime/ai/Library.h"
#include "runtime/ai/TableSet.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/scene/EntityManager.h"
#include "runtime/scene/Scene.h"

#include <map>
#include <memory>

namespace kage::ai {

void AgentSystem::load(scene::WorldContext& world, core::Diagnostics& diagnostics) {
    clear();
    // Each agent's table is a package path: compile each file once and share it.
    const Library* library = world.entities.registries().findExtension<Library>();
    if (!library) return; // no AI module: no Agent components either
    TableCatalog catalog;
    std::map<std::string, std::shared_ptr<const TableSet>> compiled;
    for (Agent* agent : agents(world.entities)) {
        scene::Entity& entity = agent->entity();
        const std::string& table = agent->table();
        if (table.empty()) continue;
        const scene::SceneEntity* description = world.scene.find(entity.name());
        core::SourceLocation where =
            description ? description->where : core::SourceLocation{world.scene.path, 1, 1};
        std::string error;
        auto file = world.files.tryResolve(table, &error);
        if (!file) {
            diagnostics.error(where,
                              "`" + entity.name() + "." + agent->name() + ".table`: " + error);
            continue;
        }
        auto& tables = compiled[*file];
        if (!tables) {
            auto set = TableSet::compile(*file, catalog, *library, diagnostics);
            if (!set) continue;
            tables = std::make_shared<const TableSet>(std::move(*set));
        }
        agent->setTables(tables, diagnostics);
    }
}

void AgentSystem::step(scene::WorldContext& world) {
    // Entities created or destroyed by the agents settle at endTick: the list holds meanwhile.
    for (Agent* agent : agents(world.entities))
        agent->update(world.fixedStep);
}

void AgentSystem::clear() {
    m_agents.clear();
    m_generation = ~std::uint64_t(0);
}

const std::vector<Agent*>& AgentSystem::agents(scene::EntityManager& entities) {
    if (m_generation == entities.generation()) return m_agents;
    m_agents.clear();
    for (scene::Entity* entity : entities.entities())
        for (const auto& component : entity->components())
            if (auto* agent = dynamic_cast<Agent*>(component.get())) m_agents.push_back(agent);
    m_generation = entities.generation();
    return m_agents;
}

} // namespace kage::ai
