#include "runtime/ai/Agent.h"

#include "runtime/scene/EntityManager.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace kage::ai {

Agent::~Agent() {
    if (m_manager) m_manager->unregisterAgent(this);
}

bool Agent::setTables(std::shared_ptr<const TableSet> tables, core::Diagnostics& diagnostics) {
    if (!tables || tables->tableCount() == 0) return false;
    const Library& library = tables->library();
    core::SourceLocation where{tables->table(0).path, 0, 0};
    const std::string& defaultName = m_defaultState;
    int defaultState =
        defaultName.empty() ? tables->table(0).startState : library.stateIndex(defaultName);
    if (defaultState < 0) {
        diagnostics.error(where,
                          defaultName.empty()
                              ? "the table declares no `defaults` and the agent has no defaultState"
                              : "unknown default state `" + defaultName + "`");
        return false;
    }
    const std::string& globalName = m_globalState;
    int globalState = globalName.empty() ? -1 : library.stateIndex(globalName);
    if (!globalName.empty() && globalState < 0) {
        diagnostics.error(where, "unknown global state `" + globalName + "`");
        return false;
    }
    m_brain = std::make_unique<AgentBrain>(std::move(tables), defaultState, globalState);
    m_brain->properties() = m_tunables;
    if (m_manager) m_brain->context().fellows = m_manager;
    m_sinceThink = 0.0;
    m_brain->start();
    return true;
}

void Agent::update(double seconds) {
    if (!m_brain) return;
    double interval = std::max(0.01, double(m_thinkInterval));
    m_sinceThink += seconds;
    // A long frame runs the ticks it owes, but never more than a few (no spiral after a stall).
    for (int i = 0; m_sinceThink >= interval && i < 4; ++i) {
        m_sinceThink -= interval;
        m_brain->think(interval);
    }
    if (m_sinceThink > interval) m_sinceThink = 0.0;
}

std::string Agent::currentState() const {
    return m_brain ? m_brain->currentStateName() : std::string();
}

std::string Agent::previousState() const {
    if (!m_brain || m_brain->machine().previousState() < 0) return {};
    return m_brain->tables().stateName(m_brain->machine().previousState());
}

std::string Agent::globalState() const {
    if (!m_brain || m_brain->machine().globalState() < 0) return {};
    return m_brain->tables().stateName(m_brain->machine().globalState());
}

AIManager* Agent::findManager() const {
    if (m_aiManager.empty()) return nullptr;
    scene::Entity* entity = this->entity().manager().find(m_aiManager);
    if (!entity) return nullptr;
    return dynamic_cast<AIManager*>(entity->componentOfType("AIManager"));
}

void Agent::onCreate() {
    m_manager = findManager();
    if (m_manager) m_manager->registerAgent(this);
}

void Agent::onPropertyChanged(int /*index*/) {
    // The bound members already hold the new value; the brain thinks with its own copy.
    if (m_brain) m_brain->properties() = m_tunables;
}

void Agent::onDestroy() {
    if (m_manager) m_manager->unregisterAgent(this);
    m_manager = nullptr;
}

void AIManager::registerAgent(Agent* agent) {
    if (agent && std::find(m_agents.begin(), m_agents.end(), agent) == m_agents.end())
        m_agents.push_back(agent);
}

void AIManager::unregisterAgent(Agent* agent) {
    m_agents.erase(std::remove(m_agents.begin(), m_agents.end(), agent), m_agents.end());
}

std::vector<Agent*> AIManager::agentsNear(const glm::vec3& point, float radius,
                                          const Agent* except) const {
    std::vector<Agent*> near;
    for (Agent* agent : m_agents) {
        if (agent == except || !agent->brain() || !agent->brain()->context().body) continue;
        if (glm::distance(agent->brain()->context().body->position(), point) <= radius)
            near.push_back(agent);
    }
    return near;
}

void AIManager::forEachAgent(const std::function<void(const FellowInfo&)>& visit) const {
    for (Agent* agent : m_agents) {
        const AgentBrain* brain = agent->brain();
        if (!brain || !brain->context().body) continue;
        FellowInfo info;
        info.identity = brain;
        info.position = brain->context().body->position();
        info.state = brain->currentStateName();
        info.isPlayer = agent->entity().name() == "Player";
        visit(info);
    }
}

} // namespace kage::ai
