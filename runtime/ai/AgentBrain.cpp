#include "runtime/ai/AgentBrain.h"

#include <algorithm>

namespace kage::ai {

AgentBrain::AgentBrain(std::shared_ptr<const TableSet> tables, int defaultState, int globalState)
    : m_tables(std::move(tables)),
      m_machine(*m_tables, 0, defaultState,
                globalState == -2 ? m_tables->library().stateIndex(kStateGlobal) : globalState) {
    m_context.properties = &m_properties;
    m_context.identity = this;
    m_context.sense = [this](std::string_view name) {
        int slot = m_tables->senseSlot(name);
        return slot >= 0 && sample(slot);
    };
    m_cache.assign(std::size_t(m_tables->senseSlotCount()), 0);
    m_seePlayerSlot = m_tables->senseSlot("SenseSeePlayer");
}

void AgentBrain::start() {
    m_context.timeInState = 0.0;
    m_machine.start(this);
}

bool AgentBrain::sample(int slot) {
    if (slot == 0) return true;
    std::uint8_t& cached = m_cache[std::size_t(slot)];
    if (cached == 0) {
        cached = 1; // a sense that (indirectly) asks for itself reads false rather than recursing
        const SenseDesc& sense = m_tables->library().sense(slot - 1);
        bool value = sense.check ? sense.check(m_context) : false;
        m_cache[std::size_t(slot)] = value ? 2 : 1;
    }
    return m_cache[std::size_t(slot)] == 2;
}

int AgentBrain::think(double elapsed) {
    ++m_ticks;
    m_context.timeInState += std::max(0.0, elapsed);
    std::fill(m_cache.begin(), m_cache.end(), std::uint8_t(0));
    int evaluated = m_machine.think([this](int slot) { return sample(slot); }, this);
    // Sight is kept up to the lose-sight radius once the player has been seen.
    if (m_seePlayerSlot >= 0) m_context.seenPlayerLastTick = sample(m_seePlayerSlot);
    return evaluated;
}

void AgentBrain::enter(int state, int /*table*/) {
    m_context.timeInState = 0.0;
    const StateDesc& desc = m_tables->library().state(state);
    if (desc.enter) desc.enter(m_context);
}

void AgentBrain::execute(int state) {
    const StateDesc& desc = m_tables->library().state(state);
    if (desc.execute) desc.execute(m_context);
}

void AgentBrain::exit(int state, int /*table*/) {
    const StateDesc& desc = m_tables->library().state(state);
    if (desc.exit) desc.exit(m_context);
}

void AgentBrain::transition(const Transition& transition) {
    if (transition.pair) m_lastFiredSense = m_tables->senseText(*transition.pair);
}

} // namespace kage::ai
