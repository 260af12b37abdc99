#pragma once

#include "runtime/ai/AgentBrain.h"
#include "runtime/scene/Entity.h"

#include <memory>
#include <string>
#include <vector>

namespace kage::ai {

class AIManager;

/**
 * The Agent component (the thesis's CAgent): which behaviour table an entity runs, its
 * default and global states, how often it thinks, and its designer-tunable properties (sight
 * radius, hearing threshold, …, see AgentProperties). Any entity using the FSM has one, the
 * player's character included. On creation it registers with the AIManager named by its
 * `aiManager` property. The table is compiled by whoever resolves package paths (the engine)
 * and handed over with setTables(); from then on update() runs think ticks every
 * `thinkInterval` seconds. The world it perceives is plugged into brain()->context().
 *
 * Every property is bound to a member (ai/Module.cpp: the tunables to the fields of
 * `m_tunables`, declared once in AgentProperties with their defaults), so the members always
 * equal the component's values; an edit reaches the brain's copy in onPropertyChanged.
 */
class Agent : public scene::Component {
public:
    ~Agent() override;

    /** Gives the agent its compiled tables and starts it in its default state (Enter once). */
    bool setTables(std::shared_ptr<const TableSet> tables, core::Diagnostics& diagnostics);
    /** Advances time; runs a think tick each time `thinkInterval` has elapsed. */
    void update(double seconds);

    AgentBrain* brain() { return m_brain.get(); }
    const AgentBrain* brain() const { return m_brain.get(); }
    /** Current, previous and global state names for the studio's debugging panels ("" when none).
     */
    std::string currentState() const;
    std::string previousState() const;
    std::string globalState() const;

    /** The designer-tunable properties as currently set on the component. */
    const AgentProperties& tunables() const { return m_tunables; }
    /** The behaviour table's package path ("" for none). */
    const std::string& table() const { return m_table; }
    float thinkInterval() const { return m_thinkInterval; }

    void onCreate() override;
    void onPropertyChanged(int index) override;
    void onDestroy() override;

private:
    // The registration binds the properties to these members.
    friend void registerModule(scene::Registries& registries);

    AIManager* findManager() const;

    std::string m_table;
    std::string m_defaultState;
    std::string m_globalState = "StateGlobal";
    float m_thinkInterval = 0.1f;
    std::string m_aiManager = "AIManager";
    AgentProperties m_tunables;

    AIManager* m_manager = nullptr;
    std::unique_ptr<AgentBrain> m_brain;
    double m_sinceThink = 0.0;
};

/**
 * The AIManager component: the agents of a world register with it, and senses ask it about
 * fellow agents (SenseFellowAgents). One per scene, on a standard entity.
 */
class AIManager : public scene::Component, public FellowAgents {
public:
    void registerAgent(Agent* agent);
    void unregisterAgent(Agent* agent);
    const std::vector<Agent*>& agents() const { return m_agents; }
    /** Registered agents within `radius` of `point`, excluding `except`. */
    std::vector<Agent*> agentsNear(const glm::vec3& point, float radius,
                                   const Agent* except = nullptr) const;
    void forEachAgent(const std::function<void(const FellowInfo&)>& visit) const override;

private:
    std::vector<Agent*> m_agents;
};

} // namespace kage::ai
