#include "runtime/ai/Agent.h"

#include "runtime/scene/EntityManager.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace kage::ai {

namespace {

float number(const scene::Component& component, std::string_view name, float fallback) {
    if (component.type().propertyIndex(name) < 0) return fallback;
    const core::PropertyValue& value = component.get(name);
    if (const double* d = std::get_if<double>(&value)) return float(*d);
    if (const long long* i = std::get_if<long long>(&value)) return float(*i);
    return fallback;
}

std::string text(const scene::Component& component, std::string_view name) {
    if (component.type().propertyIndex(name) < 0) return {};
    if (const std::string* s = std::get_if<std::string>(&component.get(name))) return *s;
    return {};
}

} // namespace

Agent::~Agent() {
    if (m_manager) m_manager->unregisterAgent(this);
}

AgentProperties Agent::tunables() const {
    AgentProperties p;
    p.sightRadius = number(*this, "sightRadius", p.sightRadius);
    p.loseSightRadius = number(*this, "loseSightRadius", p.loseSightRadius);
    p.peripheralHalfAngle = number(*this, "peripheralHalfAngle", p.peripheralHalfAngle);
    p.lightThreshold = number(*this, "lightThreshold", p.lightThreshold);
    p.hearingThreshold = number(*this, "hearingThreshold", p.hearingThreshold);
    p.nearDistance = number(*this, "nearDistance", p.nearDistance);
    p.farDistance = number(*this, "farDistance", p.farDistance);
    p.astrayThreshold = number(*this, "astrayThreshold", p.astrayThreshold);
    p.timedAlertDuration = number(*this, "timedAlertDuration", p.timedAlertDuration);
    p.health = number(*this, "health", p.health);
    p.lowHealthLevel = number(*this, "lowHealthLevel", p.lowHealthLevel);
    p.faintDuration = number(*this, "faintDuration", p.faintDuration);
    p.fellowRadius = number(*this, "fellowRadius", p.fellowRadius);
    return p;
}

bool Agent::setTables(std::shared_ptr<const TableSet> tables, core::Diagnostics& diagnostics) {
    if (!tables || tables->tableCount() == 0) return false;
    const Library& library = tables->library();
    core::SourceLocation where{tables->table(0).path, 0, 0};
    std::string defaultName = text(*this, "defaultState");
    int defaultState =
        defaultName.empty() ? tables->table(0).startState : library.stateIndex(defaultName);
    if (defaultState < 0) {
        diagnostics.error(where,
                          defaultName.empty()
                              ? "the table declares no `defaults` and the agent has no defaultState"
                              : "unknown default state `" + defaultName + "`");
        return false;
    }
    std::string globalName = text(*this, "globalState");
    int globalState = globalName.empty() ? -1 : library.stateIndex(globalName);
    if (!globalName.empty() && globalState < 0) {
        diagnostics.error(where, "unknown global state `" + globalName + "`");
        return false;
    }
    m_brain = std::make_unique<AgentBrain>(std::move(tables), defaultState, globalState);
    m_brain->properties() = tunables();
    if (m_manager) m_brain->context().fellows = m_manager;
    m_sinceThink = 0.0;
    m_brain->start();
    return true;
}

void Agent::update(double seconds) {
    if (!m_brain) return;
    double interval = std::max(0.01, double(number(*this, "thinkInterval", 0.1f)));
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
    std::string name = text(*this, "aiManager");
    if (name.empty()) return nullptr;
    scene::Entity* entity = this->entity().manager().find(name);
    if (!entity) return nullptr;
    return dynamic_cast<AIManager*>(entity->componentOfType("AIManager"));
}

void Agent::onCreate() {
    m_manager = findManager();
    if (m_manager) m_manager->registerAgent(this);
}

void Agent::onPropertyChanged(int /*index*/) {
    if (m_brain) m_brain->properties() = tunables();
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
