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
    AgentProperties tunables() const;

    void onCreate() override;
    void onPropertyChanged(int index) override;
    void onDestroy() override;

private:
    AIManager* findManager() const;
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
