#pragma once

#include "runtime/ai/StateMachine.h"
#include "runtime/ai/World.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace kage::ai {

/**
 * The thinking of one agent in a world: its StateMachine, its tunable properties, and the
 * world it perceives (World.h interfaces). think() samples each sense at most once per tick,
 * lazily, the first time a pair (or a composite sense) asks for it, and keeps the value for
 * the rest of the tick; states' Enter/Execute/Exit are the library's. `kage fsm` runs the same
 * StateMachine with senses from a trace, which is why the tester agrees with a level.
 * \code
 * AgentBrain brain(tables, tables->table(0).startState);
 * brain.context().body = &myBody;   // plug the world in
 * brain.start();
 * brain.think(0.1);                 // every thinkInterval seconds
 * \endcode
 */
class AgentBrain : private StateHooks {
public:
    AgentBrain(std::shared_ptr<const TableSet> tables, int defaultState, int globalState = -2);

    /** The world and properties the senses and states read; fill before start(). */
    AgentContext& context() { return m_context; }
    const AgentContext& context() const { return m_context; }
    AgentProperties& properties() { return m_properties; }

    void start();
    /** One think tick, `elapsed` seconds after the previous one. Returns pairs evaluated. */
    int think(double elapsed);

    const StateMachine& machine() const { return m_machine; }
    const TableSet& tables() const { return *m_tables; }
    const std::string& currentStateName() const {
        return m_tables->stateName(m_machine.currentState());
    }
    /** The sense of the last pair that changed the state ("not_SenseSeePlayer"), or "". */
    const std::string& lastFiredSense() const { return m_lastFiredSense; }
    /** How many ticks have run. */
    std::uint64_t tickCount() const { return m_ticks; }

private:
    bool sample(int slot);
    void enter(int state, int table) override;
    void execute(int state) override;
    void exit(int state, int table) override;
    void transition(const Transition& transition) override;

    std::shared_ptr<const TableSet> m_tables;
    StateMachine m_machine;
    AgentProperties m_properties;
    AgentContext m_context;
    std::vector<std::uint8_t> m_cache; // per slot: 0 not sampled this tick, 1 false, 2 true
    int m_seePlayerSlot = -1;
    std::string m_lastFiredSense;
    std::uint64_t m_ticks = 0;
};

} // namespace kage::ai
